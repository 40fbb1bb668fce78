//! Checkpoints: the whole state (contact history included) as bytes, versioned and
//! checksummed, so that a restored run continues bit-identically and a damaged file is
//! refused rather than resumed wrong. The engine writes no files; the caller stores the
//! bytes.

use crate::{DemError, State};

/// The first bytes of every checkpoint.
const MAGIC: [u8; 8] = *b"dem-core";
/// The layout version: bumped whenever [`State`]'s serialized form changes (2: the
/// checksum).
pub const CHECKPOINT_VERSION: u32 = 2;

/// Bytes before the state: the magic, the version, the checksum.
const HEADER: usize = 8 + 4 + 8;

/// The 64-bit FNV-1a hash of `bytes`: any changed byte changes it, which is all a
/// checkpoint needs (it guards against damage, not tampering).
fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn config() -> impl bincode::config::Config {
    bincode::config::standard().with_fixed_int_encoding()
}

impl State {
    /// The state as checkpoint bytes (magic, version, the body's checksum, then the state
    /// by bincode 2).
    #[must_use]
    pub fn to_checkpoint(&self) -> Vec<u8> {
        let mut bytes = MAGIC.to_vec();
        bytes.extend_from_slice(&CHECKPOINT_VERSION.to_le_bytes());
        // Serializing plain data into a Vec cannot fail.
        let body = bincode::serde::encode_to_vec(self, config())
            .unwrap_or_else(|e| unreachable!("encoding a state into memory failed: {e}"));
        bytes.extend_from_slice(&checksum(&body).to_le_bytes());
        bytes.extend_from_slice(&body);
        bytes
    }

    /// Restores a state from [`State::to_checkpoint`]'s bytes.
    ///
    /// # Errors
    ///
    /// [`DemError::Checkpoint`] when the bytes are not a checkpoint, are of another
    /// version, fail their checksum (damaged or truncated), or do not decode.
    pub fn from_checkpoint(bytes: &[u8]) -> Result<Self, DemError> {
        if bytes.len() < MAGIC.len() + 4 || bytes[..MAGIC.len()] != MAGIC {
            return Err(DemError::Checkpoint("not a dem-core checkpoint".into()));
        }
        let version = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
        if version != CHECKPOINT_VERSION {
            return Err(DemError::Checkpoint(format!(
                "version {version}, but this build reads version {CHECKPOINT_VERSION}"
            )));
        }
        if bytes.len() < HEADER {
            return Err(DemError::Checkpoint("truncated before its checksum".into()));
        }
        let mut stored = [0u8; 8];
        stored.copy_from_slice(&bytes[12..HEADER]);
        if u64::from_le_bytes(stored) != checksum(&bytes[HEADER..]) {
            return Err(DemError::Checkpoint(
                "the checksum does not match: the checkpoint is damaged or truncated".into(),
            ));
        }
        let header = HEADER;
        let (mut state, used): (Self, usize) =
            bincode::serde::decode_from_slice(&bytes[header..], config())
                .map_err(|e| DemError::Checkpoint(format!("cannot decode: {e}")))?;
        if used != bytes.len() - header {
            return Err(DemError::Checkpoint(format!(
                "{} trailing bytes after the state",
                bytes.len() - header - used
            )));
        }
        state.check_consistent()?;
        state.refresh_world();
        Ok(state)
    }
}
