//! Checkpoints: the whole state (contact history included) as bytes, versioned, so that
//! a restored run continues bit-identically. The engine writes no files; the caller
//! stores the bytes.

use crate::{DemError, State};

/// The first bytes of every checkpoint.
const MAGIC: [u8; 8] = *b"dem-core";
/// The layout version: bumped whenever [`State`]'s serialized form changes.
pub const CHECKPOINT_VERSION: u32 = 1;

fn config() -> impl bincode::config::Config {
    bincode::config::standard().with_fixed_int_encoding()
}

impl State {
    /// The state as checkpoint bytes (magic, version, then the state by bincode 2).
    #[must_use]
    pub fn to_checkpoint(&self) -> Vec<u8> {
        let mut bytes = MAGIC.to_vec();
        bytes.extend_from_slice(&CHECKPOINT_VERSION.to_le_bytes());
        // Serializing plain data into a Vec cannot fail.
        let body = bincode::serde::encode_to_vec(self, config())
            .unwrap_or_else(|e| unreachable!("encoding a state into memory failed: {e}"));
        bytes.extend_from_slice(&body);
        bytes
    }

    /// Restores a state from [`State::to_checkpoint`]'s bytes.
    ///
    /// # Errors
    ///
    /// [`DemError::Checkpoint`] when the bytes are not a checkpoint, are of another
    /// version, or do not decode (truncated or corrupt).
    pub fn from_checkpoint(bytes: &[u8]) -> Result<Self, DemError> {
        let header = MAGIC.len() + 4;
        if bytes.len() < header || bytes[..MAGIC.len()] != MAGIC {
            return Err(DemError::Checkpoint("not a dem-core checkpoint".into()));
        }
        let version = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
        if version != CHECKPOINT_VERSION {
            return Err(DemError::Checkpoint(format!(
                "version {version}, but this build reads version {CHECKPOINT_VERSION}"
            )));
        }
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
