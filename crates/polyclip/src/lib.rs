//! Convex polygons for the 2D discrete element method: validated construction, area,
//! centroid, polar moment, rigid motions, and the overlap of two convex polygons with the
//! contact chord that gives the contact force its direction (paper Eq. 3, Fig. 3).
//!
//! The overlap is the kernel of a polygon DEM, called for every candidate pair at every
//! step, so it allocates nothing, never panics and never returns a NaN for valid
//! polygons. Its contact chord is the gradient of the overlap area with respect to moving
//! the second polygon (see [`overlap`](mod@overlap)), so a force along it does the work
//! the overlap's change says.
//!
//! # Examples
//!
//! ```
//! # fn main() -> Result<(), polyclip::PolygonError> {
//! use polyclip::{overlap, ConvexPolygon, Vec2};
//!
//! let triangle = ConvexPolygon::new(vec![Vec2::new(0.0, 0.0), Vec2::new(2.0, 0.0), Vec2::new(1.0, 2.0)])?;
//! let pushed = triangle.translated(Vec2::new(1.5, 0.5));
//! let contact = overlap(&triangle, &pushed).expect("they overlap");
//! // The force pushes the second polygon away from the first, through the chord.
//! assert!(contact.normal.dot(pushed.centroid() - triangle.centroid()) > 0.0);
//! assert!(contact.area > 0.0 && contact.chord_length > 0.0);
//! # Ok(())
//! # }
//! ```
#![warn(missing_docs)]

/// The crate's version, as its manifest gives it (recorded in the outputs that use it).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

pub mod clip;
mod error;
pub mod overlap;
mod polygon;
pub mod pore;
mod vec2;
pub mod walk;

pub use error::PolygonError;
pub use overlap::{Chord, Containment, Overlap, intersection, overlap, overlap_shifted};
pub use polygon::{Aabb, ConvexPolygon, MAX_VERTICES, Tolerances};
pub use vec2::Vec2;
pub use walk::{
    Coherence, Contact, CrossingHint, contact_coherent, contact_hinted, overlap_hinted,
};
