pub mod bench_opt;
pub mod bench_sim;
pub mod convert_config;
pub mod experiments;
pub mod model;
pub mod optimize;
pub mod run;
pub mod validate;
