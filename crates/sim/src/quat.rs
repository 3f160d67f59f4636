//! Quaternion helpers in f64 (w, x, y, z), for the model-level geometry that runs outside
//! rapier (the T1's standing height, the feet's lowest corners against SimSpark's).

/// The Hamilton product `a b`.
pub fn qmul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    [
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ]
}

/// `v` rotated by the unit quaternion `q`.
pub fn qrot(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let p = qmul(
        qmul(q, [0.0, v[0], v[1], v[2]]),
        [q[0], -q[1], -q[2], -q[3]],
    );
    [p[1], p[2], p[3]]
}

/// World z of the lowest corner of a box with `half` extents, centred at `centre`, turned by `q`.
pub fn box_lowest_z(centre: [f64; 3], q: [f64; 4], half: [f64; 3]) -> f64 {
    let mut m = f64::MAX;
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0, 1.0] {
                let p = qrot(q, [sx * half[0], sy * half[1], sz * half[2]]);
                m = m.min(centre[2] + p[2]);
            }
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lowest_corner_of_a_flat_and_a_tilted_box() {
        let id = [1.0, 0.0, 0.0, 0.0];
        let z = box_lowest_z([0.0, 0.0, 0.01], id, [0.04, 0.08, 0.01]);
        assert!(z.abs() < 1e-15, "{z}");
        // Rolled 30 deg about y (a foot's long axis): a long edge goes down by
        // 0.04 sin 30 + 0.01 cos 30.
        let h = 15f64.to_radians();
        let q = [h.cos(), 0.0, h.sin(), 0.0];
        let z = box_lowest_z([0.0, 0.0, 0.0], q, [0.04, 0.08, 0.01]);
        let want = -(0.04 * 0.5 + 0.01 * 30f64.to_radians().cos());
        assert!((z - want).abs() < 1e-12, "{z} vs {want}");
    }
}
