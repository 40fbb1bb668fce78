//! The band's packing: a Voronoi tessellation of `layers + 2` rows, whose bottom and top
//! rows, unshrunk, are the blocks' rough faces and whose middle rows, each cell shrunk
//! about its centroid, are the grains (DESIGN.md, Units and geometry).

use dem_core::Setup;
use polyclip::ConvexPolygon;
use voronoi::{Tessellation, TessellationConfig, VoronoiError, tessellate};

/// What can go wrong building a packing.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PackingError {
    /// The tessellation could not be built.
    #[error("the tessellation: {0}")]
    Tessellation(#[from] VoronoiError),
    /// A cell could not be shrunk.
    #[error("cell {cell} cannot be shrunk by {shrink}: {reason}")]
    Shrink {
        /// The cell.
        cell: usize,
        /// The shrink factor.
        shrink: f64,
        /// Why.
        reason: String,
    },
    /// A face row came out empty (too few rows for two faces and a band).
    #[error("the {which} face has no cells: the strip needs at least 3 rows")]
    NoFace {
        /// "lower" or "upper".
        which: &'static str,
    },
}

/// A packing ready for the engine, with the tessellation it came from.
#[derive(Clone, Debug)]
pub struct Packing {
    /// The raw tessellation, both face rows included, before shrinking.
    pub tessellation: Tessellation,
    /// The grains and the two faces, at rest, the upper block's mass left to the caller
    /// (set to 1 kg).
    pub setup: Setup,
}

/// Tessellates `config` (its strip's rows are the band's layers plus the two face rows)
/// and shrinks the middle rows' cells by `shrink` into grains. A cell belongs to a face
/// when its seed lies in the bottom or top row of the lattice, so a face is the cells
/// against its wall, and the faces tile the strip from the walls to their jagged edges.
///
/// # Errors
///
/// [`PackingError`] for a bad tessellation configuration, a bad shrink, or a face row
/// with no cells.
pub fn build(config: &TessellationConfig, shrink: f64) -> Result<Packing, PackingError> {
    let tessellation = tessellate(config)?;
    let strip = tessellation.strip();
    let row = strip.lattice.row_spacing_m(strip.cell_size_m);
    let height = tessellation.height_m();
    let (mut grains, mut lower, mut upper) = (Vec::new(), Vec::new(), Vec::new());
    for (i, cell) in tessellation.cells().iter().enumerate() {
        let y = cell.seed().y;
        if y < row {
            lower.push(cell.polygon().clone());
        } else if y > height - row {
            upper.push(cell.polygon().clone());
        } else {
            let grain: ConvexPolygon =
                cell.polygon()
                    .scaled(shrink)
                    .map_err(|e| PackingError::Shrink {
                        cell: i,
                        shrink,
                        reason: e.to_string(),
                    })?;
            grains.push(grain);
        }
    }
    if lower.is_empty() {
        return Err(PackingError::NoFace { which: "lower" });
    }
    if upper.is_empty() {
        return Err(PackingError::NoFace { which: "upper" });
    }
    let setup = Setup {
        period_m: tessellation.width_m(),
        grains,
        lower_face: lower,
        lower_back_y_m: 0.0,
        upper_face: upper,
        upper_back_y_m: height,
        upper_mass_kg: 1.0,
    };
    Ok(Packing {
        tessellation,
        setup,
    })
}
