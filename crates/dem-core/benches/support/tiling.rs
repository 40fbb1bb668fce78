//! Large packings for the benchmarks without hours of settling: copies of one settled,
//! loaded packing side by side and on top of each other.
//!
//! **Side by side.** The tessellation is periodic in x, so copies of every polygon
//! (grains and both faces) moved by k·L tile a strip of period nx·L seamlessly, the
//! contacts across the seam included.
//!
//! **On top of each other.** Each copy keeps both its faces, moved up by j·H with H the
//! settled height from the lower block's back to the upper block's (the flat backs of
//! neighbouring copies meet). Only the top copy's upper face is the upper block's; every
//! other face polygon is fused to the fixed lower block. Each copy is then its settled
//! packing between its two faces exactly as it came to rest, the same overlaps and so
//! the same forces, and the stack is in equilibrium under the load from the first step:
//! the cost per polygon of a step is that of the settled packing.
//!
//! A setup carries no contact history, so the copies start without the settled
//! packing's tangential springs, and the grains shift until friction carries its share
//! again. The 10 × 30 packing rebuilt so moves its grains at up to 0.7 m/s at first
//! (0.2 m/s after 300 steps), keeps its 531 contacts within two, and rebuilds its
//! neighbour list once in 300 steps.
//!
//! Stacking grains alone, with the faces at the bottom and the top only, does not work:
//! the jagged profiles of neighbouring copies do not fit, so a gap must separate them,
//! and every copy above a gap falls freely and springs apart. Under σ = 4 MPa with the
//! default Y = 160 MPa the contacts are strained by 2.5%, and releasing them sends the
//! grains off at a few m/s (σ/√(ρY)): contacts open and the neighbour list is rebuilt
//! every few steps.

use dem_core::{Params, Setup};
use polyclip::Vec2;

use crate::packing::moved;

/// The polygons of a setup: grains and face polygons.
pub(crate) fn polygon_count(setup: &Setup) -> usize {
    setup.grains.len() + setup.lower_face.len() + setup.upper_face.len()
}

/// `nx` copies of `tile` (a settled packing, [`dem_core::State::to_setup`]) side by
/// side and `ny` on top of each other, the upper block's mass `σ·(nx·L)·h/g` for the
/// load `σ·(nx·L)·h` on it. Grains are numbered copy by copy, the rows of copies from
/// the bottom.
pub(crate) fn tiled(tile: &Setup, params: &Params, nx: usize, ny: usize, sigma_pa: f64) -> Setup {
    let (l, h) = (tile.period_m, tile.upper_back_y_m - tile.lower_back_y_m);
    let copies = || {
        (0..ny).flat_map(move |j| (0..nx).map(move |k| (j, Vec2::new(k as f64 * l, j as f64 * h))))
    };
    let mut setup = Setup {
        period_m: nx as f64 * l,
        grains: Vec::with_capacity(nx * ny * tile.grains.len()),
        lower_face: Vec::new(),
        lower_back_y_m: tile.lower_back_y_m,
        upper_face: Vec::new(),
        upper_back_y_m: tile.upper_back_y_m + (ny - 1) as f64 * h,
        upper_mass_kg: 0.0,
    };
    for (_, offset) in copies() {
        setup
            .grains
            .extend(tile.grains.iter().map(|p| moved(p, offset)));
    }
    for (j, offset) in copies() {
        setup
            .lower_face
            .extend(tile.lower_face.iter().map(|p| moved(p, offset)));
        // Only the top copy's upper face moves: the others are fused to the fixed block.
        let upper = if j + 1 == ny {
            &mut setup.upper_face
        } else {
            &mut setup.lower_face
        };
        upper.extend(tile.upper_face.iter().map(|p| moved(p, offset)));
    }
    setup.upper_mass_kg = sigma_pa * setup.period_m * params.thickness_m / params.gravity_m_s2;
    setup
}
