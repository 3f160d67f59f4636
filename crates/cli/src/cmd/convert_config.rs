//! `skillopt convert-config FILE.conf`: a thesis-style (`key = value;`) optimizer config as
//! TOML, validated before it is written.

use std::path::PathBuf;

use anyhow::Context;
use skillopt_optimizer::config::Config;
use skillopt_optimizer::convert::convert_config;

#[derive(clap::Args)]
pub struct Args {
    /// The thesis-style config (appendix A / C syntax).
    file: PathBuf,
    /// Write the TOML here instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Write the TOML even if it does not validate (e.g. an objective name we do not know).
    #[arg(long)]
    no_validate: bool,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let name = a.file.display().to_string();
    let text = std::fs::read_to_string(&a.file).with_context(|| format!("cannot read {name}"))?;
    let toml = convert_config(&text)
        .map_err(|e| anyhow::anyhow!("{name}:{}:{}: {}", e.line, e.column, e.message))?;
    if !a.no_validate {
        Config::parse(&toml, &format!("{name} (converted to TOML)"))
            .map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    match a.output {
        Some(out) => {
            std::fs::write(&out, toml).with_context(|| format!("cannot write {}", out.display()))?
        }
        None => print!("{toml}"),
    }
    Ok(())
}
