//! Where the shared token comes from (never a command line, which every user of the
//! machine can read with `ps`): `--token-file FILE` / `SKILLOPT_TOKEN_FILE`, or the
//! `SKILLOPT_TOKEN` environment variable. A token `skillopt optimize` generates is written
//! to a file only its owner may read, and workers are told that file's path.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, anyhow, bail};
use skillopt_net::Token;

/// Name of the generated token's file inside the run directory.
pub const TOKEN_FILE: &str = "token";

/// Longest token file read, bytes (a token is a short line; this bounds a wrong path).
const MAX_TOKEN_FILE_BYTES: u64 = 4096;

/// The token from a file: its first line, surrounding whitespace removed.
pub fn read_token_file(path: &Path) -> anyhow::Result<Token> {
    let meta = std::fs::metadata(path)
        .with_context(|| format!("--token-file {}: cannot read it", path.display()))?;
    if meta.len() > MAX_TOKEN_FILE_BYTES {
        bail!(
            "--token-file {}: {} bytes; a token file holds one short line (at most {MAX_TOKEN_FILE_BYTES} bytes)",
            path.display(),
            meta.len()
        );
    }
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("--token-file {}: cannot read it", path.display()))?;
    let line = text.lines().next().unwrap_or("").trim();
    Token::new(line.to_string()).map_err(|e| anyhow!("--token-file {}: {e}", path.display()))
}

/// The token given by file or environment, if any (the file wins when both are given).
pub fn given_token(file: Option<&Path>, env_token: Option<&str>) -> anyhow::Result<Option<Token>> {
    if let Some(f) = file {
        return read_token_file(f).map(Some);
    }
    match env_token {
        Some(t) => Token::new(t.to_string())
            .map(Some)
            .map_err(|e| anyhow!("SKILLOPT_TOKEN: {e}")),
        None => Ok(None),
    }
}

/// Writes `token` to `dir/token`, readable and writable by its owner only (0600 from
/// creation on, so it is never readable by others, not even for a moment).
pub fn write_token_file(dir: &Path, token: &Token) -> anyhow::Result<PathBuf> {
    let path = dir.join(TOKEN_FILE);
    let mut options = std::fs::OpenOptions::new();
    options.write(true).create(true).truncate(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.mode(0o600);
    }
    let mut f = options
        .open(&path)
        .with_context(|| format!("cannot write the token file {}", path.display()))?;
    #[cfg(unix)]
    {
        // An existing file keeps its mode on open: make it 0600 too.
        use std::os::unix::fs::PermissionsExt;
        f.set_permissions(std::fs::Permissions::from_mode(0o600))
            .with_context(|| format!("cannot restrict {}", path.display()))?;
    }
    writeln!(f, "{}", token.expose_secret())
        .with_context(|| format!("cannot write the token file {}", path.display()))?;
    Ok(path)
}
