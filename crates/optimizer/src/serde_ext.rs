//! serde helpers: JSON has no infinity, but bounds may be infinite.

/// `Vec<f64>` whose non-finite entries are written as the strings "inf", "-inf", "nan".
pub mod f64_vec {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    #[derive(Serialize, Deserialize)]
    #[serde(untagged)]
    enum Num {
        F(f64),
        S(String),
    }

    pub fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        let out: Vec<Num> = v
            .iter()
            .map(|x| {
                if x.is_finite() {
                    Num::F(*x)
                } else if x.is_nan() {
                    Num::S("nan".into())
                } else if *x > 0.0 {
                    Num::S("inf".into())
                } else {
                    Num::S("-inf".into())
                }
            })
            .collect();
        out.serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        let raw = Vec::<Num>::deserialize(d)?;
        raw.into_iter()
            .map(|n| match n {
                Num::F(x) => Ok(x),
                Num::S(s) => match s.as_str() {
                    "inf" => Ok(f64::INFINITY),
                    "-inf" => Ok(f64::NEG_INFINITY),
                    "nan" => Ok(f64::NAN),
                    other => Err(serde::de::Error::custom(format!(
                        "expected a number, \"inf\", \"-inf\" or \"nan\", found {other:?}"
                    ))),
                },
            })
            .collect()
    }
}
