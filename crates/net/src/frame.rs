//! Length-prefixed frames: a u32 big-endian byte count, then that many bytes of
//! payload (the same framing SimSpark uses for its S-expressions; the rules are
//! `skillopt_frame`'s). Sizes are capped before anything is allocated, so a hostile length
//! prefix costs nothing. This module adds the async reads and writes, the ban on empty
//! frames and the JSON messages.

use serde::Serialize;
use serde::de::DeserializeOwned;
use tokio::io::{AsyncRead, AsyncReadExt, AsyncWrite, AsyncWriteExt};

/// Default cap on one frame's payload: 1 MiB (a behaviour XML is a few tens of KiB).
pub const DEFAULT_MAX_FRAME_BYTES: u32 = 1 << 20;

/// Cap on frames before the peer has proven it holds the token: the handshake
/// messages are a few hundred bytes, so an unauthenticated peer cannot make us
/// buffer a megabyte.
pub const HANDSHAKE_MAX_FRAME_BYTES: u32 = 4096;

#[derive(Debug, thiserror::Error)]
pub enum FrameError {
    #[error("connection closed by peer")]
    Closed,
    #[error("frame of {len} bytes exceeds the cap of {max} bytes")]
    Oversized { len: u32, max: u32 },
    #[error("empty frame")]
    Empty,
    #[error("malformed message in frame: {0}")]
    Malformed(#[from] serde_json::Error),
    #[error("i/o error: {0}")]
    Io(#[from] std::io::Error),
}

impl From<skillopt_frame::Oversized> for FrameError {
    fn from(skillopt_frame::Oversized { len, max }: skillopt_frame::Oversized) -> FrameError {
        FrameError::Oversized { len, max }
    }
}

/// Reads one frame's payload. `Closed` only for a clean EOF before the header;
/// an EOF inside a frame is an `Io` error (truncated frame).
pub async fn read_frame<R: AsyncRead + Unpin>(
    reader: &mut R,
    max_bytes: u32,
) -> Result<Vec<u8>, FrameError> {
    let mut header = [0u8; 4];
    let mut filled = 0;
    while filled < 4 {
        let n = reader.read(&mut header[filled..]).await?;
        if n == 0 {
            if filled == 0 {
                return Err(FrameError::Closed);
            }
            return Err(FrameError::Io(std::io::ErrorKind::UnexpectedEof.into()));
        }
        filled += n;
    }
    let len = skillopt_frame::payload_len(header, max_bytes)?;
    if len == 0 {
        return Err(FrameError::Empty);
    }
    let mut payload = vec![0u8; len as usize];
    reader.read_exact(&mut payload).await?;
    Ok(payload)
}

/// Writes one frame (header + payload) and flushes it.
pub async fn write_frame<W: AsyncWrite + Unpin>(
    writer: &mut W,
    payload: &[u8],
    max_bytes: u32,
) -> Result<(), FrameError> {
    // One buffer, one write: header and payload leave in the same segment.
    let mut buf = Vec::new();
    skillopt_frame::encode(&mut buf, payload, max_bytes)?;
    if payload.is_empty() {
        return Err(FrameError::Empty);
    }
    writer.write_all(&buf).await?;
    writer.flush().await?;
    Ok(())
}

/// Reads one frame and decodes its JSON message.
pub async fn read_message<R: AsyncRead + Unpin, T: DeserializeOwned>(
    reader: &mut R,
    max_bytes: u32,
) -> Result<T, FrameError> {
    let payload = read_frame(reader, max_bytes).await?;
    Ok(serde_json::from_slice(&payload)?)
}

/// Encodes a message as JSON and writes it as one frame.
pub async fn write_message<W: AsyncWrite + Unpin, T: Serialize>(
    writer: &mut W,
    msg: &T,
    max_bytes: u32,
) -> Result<(), FrameError> {
    let payload = serde_json::to_vec(msg)?;
    write_frame(writer, &payload, max_bytes).await
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn frame_round_trip_and_header_is_big_endian() {
        let mut buf = Vec::new();
        write_frame(&mut buf, b"hello", 100).await.unwrap();
        assert_eq!(&buf[..4], &[0, 0, 0, 5]);
        let mut r = &buf[..];
        assert_eq!(read_frame(&mut r, 100).await.unwrap(), b"hello");
        assert!(matches!(
            read_frame(&mut r, 100).await,
            Err(FrameError::Closed)
        ));
    }

    #[tokio::test]
    async fn oversized_header_is_rejected_before_reading_the_body() {
        // "GET " as a length prefix: 0x47455420 bytes, far over the cap.
        let mut r: &[u8] = b"GET / HTTP/1.1\r\n";
        match read_frame(&mut r, DEFAULT_MAX_FRAME_BYTES).await {
            Err(FrameError::Oversized { len, max }) => {
                assert_eq!(len, 0x4745_5420);
                assert_eq!(max, DEFAULT_MAX_FRAME_BYTES);
            }
            other => panic!("expected Oversized, got {other:?}"),
        }
    }

    #[tokio::test]
    async fn truncated_and_empty_frames_are_errors() {
        let mut r: &[u8] = &[0, 0, 0, 10, b'a', b'b'];
        assert!(matches!(
            read_frame(&mut r, 100).await,
            Err(FrameError::Io(_))
        ));
        let mut r: &[u8] = &[0, 0];
        assert!(matches!(
            read_frame(&mut r, 100).await,
            Err(FrameError::Io(_))
        ));
        let mut r: &[u8] = &[0, 0, 0, 0];
        assert!(matches!(
            read_frame(&mut r, 100).await,
            Err(FrameError::Empty)
        ));
        let mut w = Vec::new();
        assert!(matches!(
            write_frame(&mut w, &[0u8; 101], 100).await,
            Err(FrameError::Oversized { len: 101, max: 100 })
        ));
    }

    #[tokio::test]
    async fn garbage_payload_is_malformed() {
        let mut buf = Vec::new();
        write_frame(&mut buf, b"\xff\xfe not json", 100)
            .await
            .unwrap();
        let mut r = &buf[..];
        let res: Result<serde_json::Value, _> = read_message(&mut r, 100).await;
        assert!(matches!(res, Err(FrameError::Malformed(_))));
    }
}
