//! The shared-token challenge. The token never travels: each side proves it holds
//! it with HMAC-SHA256 over both sides' fresh random nonces.
//!
//! - coordinator -> worker: `challenge` with nonce `C` (32 random bytes);
//! - worker -> coordinator: `hello` with its nonce `W` and
//!   `HMAC(token, "skillopt/1 worker" || C || W)`;
//! - coordinator -> worker: `welcome` with `HMAC(token, "skillopt/1 coordinator" || C || W)`.
//!
//! The role labels keep one side's proof from being replayed as the other's
//! (reflection); the fresh nonces on both sides keep a recorded proof from being
//! replayed in another session. Verification is constant-time (`hmac`'s `verify_slice`).

use hmac::{Hmac, KeyInit, Mac};
use sha2::Sha256;

/// Length of each side's nonce, bytes.
pub const NONCE_BYTES: usize = 32;

const WORKER_LABEL: &[u8] = b"skillopt/1 worker";
const COORDINATOR_LABEL: &[u8] = b"skillopt/1 coordinator";

/// The shared secret. Its `Debug` never shows the value, so it cannot leak into logs.
#[derive(Clone, PartialEq, Eq)]
pub struct Token(String);

#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum TokenError {
    #[error("the token is empty: give --token T or set SKILLOPT_TOKEN")]
    Empty,
}

impl Token {
    pub fn new(secret: impl Into<String>) -> Result<Self, TokenError> {
        let s = secret.into();
        if s.trim().is_empty() {
            return Err(TokenError::Empty);
        }
        Ok(Self(s))
    }

    /// A fresh random token: 32 bytes from the OS, as 64 hex digits.
    pub fn generate() -> Self {
        Self(hex_encode(&random_bytes::<32>()))
    }

    /// The secret itself, e.g. to print how a worker joins.
    pub fn expose_secret(&self) -> &str {
        &self.0
    }

    fn mac(&self, label: &[u8], coordinator_nonce: &[u8], worker_nonce: &[u8]) -> Hmac<Sha256> {
        let mut mac = <Hmac<Sha256> as KeyInit>::new_from_slice(self.0.as_bytes())
            .expect("HMAC takes keys of any length");
        mac.update(label);
        mac.update(coordinator_nonce);
        mac.update(worker_nonce);
        mac
    }

    /// The worker's proof, hex.
    pub fn worker_proof(&self, coordinator_nonce: &[u8], worker_nonce: &[u8]) -> String {
        hex_encode(
            &self
                .mac(WORKER_LABEL, coordinator_nonce, worker_nonce)
                .finalize()
                .into_bytes(),
        )
    }

    /// The coordinator's proof, hex.
    pub fn coordinator_proof(&self, coordinator_nonce: &[u8], worker_nonce: &[u8]) -> String {
        hex_encode(
            &self
                .mac(COORDINATOR_LABEL, coordinator_nonce, worker_nonce)
                .finalize()
                .into_bytes(),
        )
    }

    /// Constant-time check of a worker's hex proof.
    pub fn verify_worker(
        &self,
        coordinator_nonce: &[u8],
        worker_nonce: &[u8],
        proof_hex: &str,
    ) -> bool {
        verify(
            self.mac(WORKER_LABEL, coordinator_nonce, worker_nonce),
            proof_hex,
        )
    }

    /// Constant-time check of the coordinator's hex proof.
    pub fn verify_coordinator(
        &self,
        coordinator_nonce: &[u8],
        worker_nonce: &[u8],
        proof_hex: &str,
    ) -> bool {
        verify(
            self.mac(COORDINATOR_LABEL, coordinator_nonce, worker_nonce),
            proof_hex,
        )
    }
}

impl std::fmt::Debug for Token {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Token(<redacted>)")
    }
}

fn verify(mac: Hmac<Sha256>, proof_hex: &str) -> bool {
    match hex_decode(proof_hex) {
        Some(bytes) => mac.verify_slice(&bytes).is_ok(),
        None => false,
    }
}

/// `N` bytes from the operating system's CSPRNG.
pub fn random_bytes<const N: usize>() -> [u8; N] {
    let mut buf = [0u8; N];
    getrandom::fill(&mut buf).expect("the operating system's random source failed");
    buf
}

/// A fresh nonce for one handshake.
pub fn new_nonce() -> [u8; NONCE_BYTES] {
    random_bytes::<NONCE_BYTES>()
}

pub fn hex_encode(bytes: &[u8]) -> String {
    const DIGITS: &[u8; 16] = b"0123456789abcdef";
    let mut s = String::with_capacity(bytes.len() * 2);
    for b in bytes {
        s.push(DIGITS[(b >> 4) as usize] as char);
        s.push(DIGITS[(b & 15) as usize] as char);
    }
    s
}

/// Decodes lower- or upper-case hex; None for odd length or a non-hex digit.
pub fn hex_decode(s: &str) -> Option<Vec<u8>> {
    let b = s.as_bytes();
    if !b.len().is_multiple_of(2) {
        return None;
    }
    let digit = |c: u8| -> Option<u8> {
        match c {
            b'0'..=b'9' => Some(c - b'0'),
            b'a'..=b'f' => Some(c - b'a' + 10),
            b'A'..=b'F' => Some(c - b'A' + 10),
            _ => None,
        }
    };
    b.chunks(2)
        .map(|p| Some(digit(p[0])? << 4 | digit(p[1])?))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hmac_matches_rfc4231_case_2() {
        // RFC 4231 test case 2: key "Jefe", data "what do ya want for nothing?".
        let t = Token::new("Jefe").unwrap();
        let mac = t.mac(b"what do ya want ", b"for nothing?", b"");
        assert_eq!(
            hex_encode(&mac.finalize().into_bytes()),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843"
        );
    }

    #[test]
    fn proofs_verify_only_with_the_same_token_nonces_and_role() {
        let t = Token::new("s3cret").unwrap();
        let (c, w) = (new_nonce(), new_nonce());
        let p = t.worker_proof(&c, &w);
        assert!(t.verify_worker(&c, &w, &p));
        assert!(!Token::new("s3cret!").unwrap().verify_worker(&c, &w, &p));
        assert!(
            !t.verify_worker(&new_nonce(), &w, &p),
            "a proof is bound to the coordinator's nonce"
        );
        assert!(
            !t.verify_worker(&c, &new_nonce(), &p),
            "a proof is bound to the worker's nonce"
        );
        assert!(
            !t.verify_coordinator(&c, &w, &p),
            "a worker's proof cannot be reflected as the coordinator's"
        );
        assert!(t.verify_coordinator(&c, &w, &t.coordinator_proof(&c, &w)));
        assert!(!t.verify_worker(&c, &w, "zz"), "non-hex proof");
        assert!(!t.verify_worker(&c, &w, ""), "empty proof");
    }

    #[test]
    fn token_debug_is_redacted_and_empty_token_rejected() {
        let t = Token::generate();
        assert_eq!(t.expose_secret().len(), 64);
        assert!(!format!("{t:?}").contains(t.expose_secret()));
        assert_eq!(Token::new("  "), Err(TokenError::Empty));
        assert_ne!(Token::generate(), Token::generate());
    }

    #[test]
    fn hex_round_trip() {
        let b = random_bytes::<17>();
        assert_eq!(hex_decode(&hex_encode(&b)).unwrap(), b);
        assert_eq!(hex_decode("0aFf"), Some(vec![10, 255]));
        assert_eq!(hex_decode("abc"), None);
        assert_eq!(hex_decode("0g"), None);
    }
}
