pub mod bench_opt;
pub mod bench_sim;
pub mod convert_config;
pub mod experiments;
pub mod fidelity;
pub mod model;
pub mod optimize;
pub mod pick;
pub mod run;
pub mod run_mj;
pub mod run_server;
pub mod serve;
pub mod server_pool;
pub mod validate;

/// A `--physics VARIANT` flag parsed by `parse` (`skillopt_trial::physics::parse_variant` for
/// the Nao, `parse_t1_variant` for the T1); the default physics without the flag. The error
/// names the flag and the text.
pub(crate) fn physics_arg<T: Default>(
    text: Option<&str>,
    parse: fn(&str) -> Result<T, String>,
) -> anyhow::Result<T> {
    match text {
        Some(v) => parse(v).map_err(|e| anyhow::anyhow!("--physics {v}: {e}")),
        None => Ok(T::default()),
    }
}
