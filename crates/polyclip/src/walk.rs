//! The overlap of two convex polygons built from its two boundary crossings, with a hint
//! from an earlier call that finds them cheaply ([`overlap_hinted`]).
//!
//! **The plain case.** Usually the second polygon's boundary (counter-clockwise) enters
//! the first once and leaves it once. Say it enters across the first's edge `a_in` along
//! its own edge `b_in`, and leaves across `a_out` along `b_out` (edge `k` runs from vertex
//! `k` to vertex `k + 1`). The overlap is then the ring of the entry point, the second's
//! vertices `b_in + 1 ..= b_out`, the exit point and the first's vertices
//! `a_out + 1 ..= a_in`, and nothing else needs computing. The four edges are checked,
//! not trusted: both crossings must be proper (each edge's ends strictly on either side
//! of the other's line, in the entry's or the exit's sense) and each listed vertex strictly
//! inside the other polygon, every edge line of it. Then, in exact arithmetic, the ring's
//! two arcs lie on both boundaries and close up, so they are the overlap's whole boundary
//! and the two crossings are the only ones: at most one set of four edges passes.
//!
//! **Margins make that hold in floating point.** Each test asks for a side (a cross
//! product) beyond `±tol`, where `tol` is [`MARGIN`] times the polygons' size times their
//! size plus the magnitude of the coordinates: some 40 times a bound on the rounding of
//! any side these tests compute, including the rounding that rigid motions put in the
//! vertices. A test that passes is therefore true of the exact polygons, and the check
//! above passes for at most one set of edges whatever was computed. A vertex within the
//! margin of a line (a touch, a vertex on an edge, nearly coincident edges) fails it.
//!
//! **Why the hint cannot change the result.** The hint only proposes the four edges.
//! When both its crossings pass but the rest of the check fails, no set of four passes
//! (any that did would have these two crossings, the only ones that can pass), and the
//! call goes straight to the fallback. Without a hint, or when its crossings fail, a
//! search proposes the edges: it takes the first's
//! edges one by one, starting at the one into its vertex furthest toward the second, finds
//! in each the second's edges that cross it properly (the same tests), and stops once it
//! has an entry and an exit. Since at most one entry and one exit pass when any set of
//! four passes the check, the search proposes exactly the edges the check accepts,
//! whenever there are such. An edge line with the whole second polygon outside or on it
//! shows that none pass, and the search stops there. One function then builds the overlap
//! from the four edges, the same function on every path; every other case — more than two
//! crossings, containment, touches, a vertex within the margin of an edge, an overlap
//! within a few times [`TOUCH_THICKNESS`] of a touch, a chord too short to say which side
//! is which — goes to [`overlap_shifted`]. So the result is a function of the polygons and
//! the shift alone, bit for bit.
//!
//! **Cost.** With a right hint, two crossing tests (eight sides), one inside test per
//! ring vertex (one side per edge of the other polygon, less the crossing edge's, whose
//! side the crossing test has already passed with the same bits; for a vertex beside a
//! crossing, which nearly every one is, usually one distance and at most one side, when
//! it lies within the clearance of an end of the crossed edge: see
//! `Frame::inside_beside`) and the ring's area and centroid (its area alone for
//! [`contact_hinted`], which leaves the centroid out); no clipping. Without one, the
//! search adds about two rows of sides (one per vertex of the second polygon) in a
//! contact, and its crossing tests reuse those sides.
//!
//! **Coherence.** From one call to the next the polygons barely move, and each test's side
//! barely changes. [`contact_coherent`] keeps, with the hint, the least margin by which
//! the last full check's sides passed ([`Coherence`]), and while the polygons' motion
//! since (the caller's odometer) cannot have used that margin up, every test is certain
//! to pass again and is not computed: the ring, the crossing points and the checks on
//! the area and the chord are the same expressions, so the same bits.

use crate::{
    Chord, ConvexPolygon, Overlap, Vec2,
    overlap::{TOUCH_THICKNESS, furthest},
    overlap_shifted,
};

/// The rounding margin of the crossing and inside tests, relative to the polygons' size
/// `D` (twice the sum of their radii) times `D` plus the magnitude of the coordinates `M`:
/// a side passes when it is beyond `MARGIN·D·(M + D)`.
///
/// A side is a cross product of two vectors no longer than about `2D` (the tests first ask
/// the two edges to be within `D` of each other) whose ends carry rounding errors of a few
/// units of `2⁻⁵³·(M + D)`, so it is off by less than about `24·2⁻⁵³·D·(M + D)`, or
/// `2.7e-15·D·(M + D)`; 1e-13 is some 40 times that and, for 1 mm grains in a strip a few
/// cm wide, a distance of about 1e-13 m from a line, far below any mechanical overlap.
pub const MARGIN: f64 = 1e-13;

/// The rounding allowance of the clearance test in [`Frame::inside_beside`], in units of
/// the tests' margin divided by the polygon's shortest edge (1.06 would do; see there).
const CLEARANCE_SLACK: f64 = 4.0;

/// How far a point must be certain to stay from an edge line for its side to pass the
/// tests' margin `tol`, in units of `tol` over the polygons' shortest edge: the rounding of
/// the new sides, and of the certificate's own test (see [`Coherence`]).
const CERTAIN: f64 = 1.1;

/// The rounding of the distances a [`Coherence`] was measured from, in units of their
/// `tol` over the polygons' shortest edge (see [`Coherence`]).
const MEASURED: f64 = 0.1;

/// How far a point off a polygon may move, relative to the polygon's motion, per unit of
/// its distance from a point of the polygon over the length of the polygon's edge (2,
/// with 12 % for the rounding of the lengths and sides it is taken from; see
/// [`Coherence`]).
const LEVER: f64 = 2.25;

/// What the difference of two odometer readings is taken up by, relative to the later
/// reading: the `2ε` by which a caller's reading may under-count (see
/// [`contact_coherent`]) and the rounding of the product and the difference that take it
/// (`u = ε/2` of each, with `u` of the reading to spare).
const ODOMETER_ROUNDING: f64 = 4.0 * f64::EPSILON;

/// Which edges of the two polygons the overlap's boundary crossed, from an earlier call:
/// a hint that makes finding them cheap. Default = no hint.
///
/// It only says where to look first: [`overlap_hinted`] returns the same bits with any
/// hint, right, wrong or none, so a hint need not be saved with a checkpoint.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct CrossingHint {
    /// The first's entry edge, the second's entry edge, the first's exit edge, the
    /// second's exit edge, a byte each from the lowest (edge `k` runs from vertex `k` to
    /// vertex `k + 1`); all ones, no edge, for no hint. One word, so that copying a hint
    /// is one store and reading it one load: a load that spans two stores cannot be
    /// forwarded from them, and stalls.
    edges: u32,
}

/// No hint: no edge is 255 (see [`MAX_VERTICES`](crate::MAX_VERTICES)).
const NO_HINT: u32 = u32::MAX;

impl Default for CrossingHint {
    #[inline]
    fn default() -> Self {
        Self { edges: NO_HINT }
    }
}

impl std::fmt::Debug for CrossingHint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CrossingHint")
            .field("edges", &self.edges().unwrap_or_default())
            .field("known", &self.edges().is_some())
            .finish()
    }
}

impl CrossingHint {
    /// The four edges, if the hint holds any.
    #[inline]
    fn edges(self) -> Option<Edges> {
        (self.edges != NO_HINT).then(|| self.edges.to_le_bytes().map(usize::from))
    }

    /// The hint for `edges` (indices below [`MAX_VERTICES`](crate::MAX_VERTICES), so they
    /// fit a byte and none is 255).
    #[inline]
    fn at(edges: Edges) -> Self {
        Self {
            edges: u32::from_le_bytes(edges.map(|e| e as u8)),
        }
    }
}

/// The first's entry edge, the second's entry edge, the first's exit edge, the second's
/// exit edge.
type Edges = [usize; 4];

/// A [`CrossingHint`] with a certificate that its plain case's tests still pass, for
/// [`contact_coherent`]. Default = no hint and no certificate.
///
/// Like the hint, it only saves work: [`contact_coherent`] returns [`contact_hinted`]'s
/// bits with any coherence, as long as the odometer readings it was given keep their
/// contract, so it need not be saved with a checkpoint.
///
/// **What moves a side.** The check's tests ask for sides beyond the margin: the eight of
/// the two crossings, and that of each ring vertex from each edge line of the other
/// polygon. Take the exact polygons (see [`MARGIN`]: each computed side is within
/// `0.027·tol` of theirs, each vertex within `η < 0.007·tol/D`) and their motions between
/// two calls, rigid motions `g₁`, `g₂` that move the vertices of each by at most `δ₁`,
/// `δ₂`, `δ₁ + δ₂ ≤ δ` (the odometer's count). The signed distance of a point `q` of the
/// second from an edge line `L` of the first is at the new call that of `g₁⁻¹g₂(q)` from
/// `L` (`g₁` keeps signed distances), and `g₁⁻¹g₂(q)` lies within `|g₂(q) − q| +
/// |g₁(q) − q|` of `q` (`g₁⁻¹` keeps distances, and `|g₁⁻¹(q) − q| = |g₁(q) − q|`). The
/// first term is at most `δ₂`, `q` being a vertex. The second, the length of an affine
/// map of `q`, is convex in `q`: at most `δ₁` wherever `q` lies in the first polygon, and
/// elsewhere at most `δ₁ + ω·|q − x|` for a point `x` of it, `ω` the norm of `R − I` (`R`
/// the turn of `g₁`; `R − I` is a turn times `ω`), which the ends of an edge `E` of the
/// first bound by `ω·|E| ≤ 2δ₁`. So the distance moves by at most `λ·δ`, with
/// `λ = 1 + 2|q − x|/|E|`, turns included: `λ = 1` for a ring vertex, which lies in the
/// other polygon. The same holds with the polygons' roles swapped.
///
/// **The certificate.** For a crossing's side of `q` from edge `E`, `x` is the crossing
/// point and `|q − x|` the part `|σ|/(|σ| + |σ'|)` of the other edge `E'` (`σ'` the side
/// of its other end); the computed values bound the exact ones to within a few percent
/// (each side being beyond `tol`, each edge is longer than `0.97·tol/D`, some 70 times
/// `2η`), which `λ = 1 + LEVER·|E'|·|σ|/((|σ| + |σ'|)·|E|)` more than covers. A ring vertex
/// `p` that the check finds inside from the corner `c` (its test beside a crossing) is
/// further than `γ_c − drift − |p − c|` from every edge line not through `c`, and the
/// other edge at `c` gives its own distance `σ/|E|` (a crossing edge's is a crossing's
/// side); where the check tests every edge line, each gives its distance. The certificate
/// is kept as the check goes, from the sides it has computed. A computed distance `d` is
/// within `0.05·tol/e_min` of the exact one (`e_min` the shorter of the two polygons'
/// shortest edges; lengths are within `2η` and `3ε` of exact, and `ε·D < 0.0023·tol/e_min`
/// as `D > e_min`). A new side passes its test when the exact one is beyond `1.03·tol'`
/// (`tol'` the new call's margin), so when its distance is beyond `1.03·tol'/e_min`.
/// Every test of the check therefore passes again when
/// `δ < min(d/λ) − MEASURED·tol/e_min − CERTAIN·tol'/e_min`: the certificate keeps the
/// first two terms (`allowed_m`) and `CERTAIN/e_min` (`per_tol`), the `0.05·tol/e_min`
/// and `0.07·tol'/e_min` to spare covering the rounding of the certificate's own sums (a
/// few `ε·D`) and of the test (`δ` taken as the difference of the readings plus
/// `ODOMETER_ROUNDING` of the later one). The check is then skipped; the crossings' sides
/// `r₀`, `r₁` are still computed (they place the crossing points) and so is the test on
/// the edges' reach, which costs little.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coherence {
    /// The edges, as [`contact_hinted`] keeps them.
    hint: CrossingHint,
    /// How far the vertices may move (summed over the two polygons) before a side of the
    /// last full check could fail, but for the new margin (m); `-∞` for no certificate.
    allowed_m: f64,
    /// How much less they may move per unit of the new call's margin `tol` (m/m²).
    per_tol: f64,
    /// The odometer reading at that check (m).
    odometer_m: f64,
}

impl Default for Coherence {
    #[inline]
    fn default() -> Self {
        Self {
            hint: CrossingHint::default(),
            allowed_m: f64::NEG_INFINITY,
            per_tol: 0.0,
            odometer_m: 0.0,
        }
    }
}

impl Coherence {
    /// The hint alone, with no certificate.
    #[inline]
    fn uncertified(hint: CrossingHint) -> Self {
        Self {
            hint,
            ..Self::default()
        }
    }
}

/// No edge (past every index).
const NONE: usize = usize::MAX;

/// The overlap of `first` and `second` moved by `shift`, exactly as [`overlap_shifted`]
/// defines it (the same [`Overlap`], with the same conventions for the normal, the chord,
/// the area, the centroid and the midpoint), found from the two boundary crossings; `hint`
/// is read to find them fast and updated for the next call.
///
/// The result depends on `first`, `second` and `shift` only, never on `hint`, bit for bit
/// (see the [module](self)'s docs): the plain two-crossing case is built from its
/// crossings, every other case is [`overlap_shifted`]'s answer. The plain case agrees with
/// `overlap_shifted` to rounding (the two compute the same ring by different operations).
///
/// # Examples
///
/// ```
/// # fn main() -> Result<(), polyclip::PolygonError> {
/// use polyclip::{overlap_hinted, overlap_shifted, ConvexPolygon, CrossingHint, Vec2};
///
/// let square = ConvexPolygon::new(vec![
///     Vec2::new(0.0, 0.0),
///     Vec2::new(1.0, 0.0),
///     Vec2::new(1.0, 1.0),
///     Vec2::new(0.0, 1.0),
/// ])?;
/// let mut hint = CrossingHint::default();
/// let shift = Vec2::new(0.75, 0.5);
/// let cold = overlap_hinted(&square, &square, shift, &mut hint).expect("they overlap");
/// assert_ne!(hint, CrossingHint::default());
/// // The next call starts from the hint, and finds the same bits.
/// assert_eq!(overlap_hinted(&square, &square, shift, &mut hint), Some(cold));
/// let reference = overlap_shifted(&square, &square, shift).expect("they overlap");
/// assert!((cold.area - reference.area).abs() <= 1e-15 && cold.chord == reference.chord);
/// # Ok(())
/// # }
/// ```
#[must_use]
pub fn overlap_hinted(
    first: &ConvexPolygon,
    second: &ConvexPolygon,
    shift: Vec2,
    hint: &mut CrossingHint,
) -> Option<Overlap> {
    hinted(first, second, shift, hint)
}

/// The part of an [`Overlap`] that a contact law needs: what [`contact_hinted`] returns.
///
/// Laid out in the order written (`repr(C)`), the area and the chord length apart: a
/// caller that reads the two as one pair (dem-core's contact law multiplies both by the
/// same factors) would otherwise read one 16-byte load from two 8-byte stores, which the
/// processor cannot forward, and stall (dem-core's step took 10 % longer).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Contact {
    /// [`Overlap::area`].
    pub area: f64,
    /// [`Overlap::normal`].
    pub normal: Vec2,
    /// [`Overlap::chord_length`].
    pub chord_length: f64,
    /// [`Overlap::chord_midpoint`].
    pub chord_midpoint: Vec2,
}

impl From<Overlap> for Contact {
    #[inline]
    fn from(overlap: Overlap) -> Self {
        Self {
            area: overlap.area,
            normal: overlap.normal,
            chord_length: overlap.chord_length,
            chord_midpoint: overlap.chord_midpoint,
        }
    }
}

/// [`overlap_hinted`]'s area, normal, chord length and midpoint, the same bits, without
/// the centroid and the chord's ends: the plain case then adds up no first moment.
///
/// # Examples
///
/// ```
/// # fn main() -> Result<(), polyclip::PolygonError> {
/// use polyclip::{contact_hinted, overlap_hinted, Contact, ConvexPolygon, CrossingHint, Vec2};
///
/// let square = ConvexPolygon::new(vec![
///     Vec2::new(0.0, 0.0),
///     Vec2::new(1.0, 0.0),
///     Vec2::new(1.0, 1.0),
///     Vec2::new(0.0, 1.0),
/// ])?;
/// let shift = Vec2::new(0.75, 0.5);
/// let contact = contact_hinted(&square, &square, shift, &mut CrossingHint::default());
/// let overlap = overlap_hinted(&square, &square, shift, &mut CrossingHint::default());
/// assert_eq!(contact, overlap.map(Contact::from));
/// # Ok(())
/// # }
/// ```
#[must_use]
pub fn contact_hinted(
    first: &ConvexPolygon,
    second: &ConvexPolygon,
    shift: Vec2,
    hint: &mut CrossingHint,
) -> Option<Contact> {
    hinted(first, second, shift, hint)
}

/// [`contact_hinted`], the same bits, with a certificate kept in `coherence` beside the
/// hint: while the polygons have moved too little since the last full check for any of
/// its tests to change, the check is skipped (see [`Coherence`]).
///
/// `odometer_m` is the sum of two running bounds, one for each polygon, on how far any of
/// its vertices has moved (m; the polygons taken as the exact rigid motions of fixed
/// shapes that [`MARGIN`] allows for), rounded: between two calls with the same
/// `coherence`, the vertices of the first may have moved by at most `δ₁` and those of the
/// second by at most `δ₂`, with `δ₁ + δ₂` at most the difference of the readings plus
/// `2ε` of the later one (what rounding the sum of two exact bounds can lose). A
/// caller that cannot bound the motion passes `f64::INFINITY`, and no certificate holds.
/// `coherence` must come from calls with the same two polygons (moved).
///
/// # Examples
///
/// ```
/// # fn main() -> Result<(), polyclip::PolygonError> {
/// use polyclip::{contact_coherent, contact_hinted, Coherence, ConvexPolygon, CrossingHint, Vec2};
///
/// let square = ConvexPolygon::new(vec![
///     Vec2::new(0.0, 0.0),
///     Vec2::new(1.0, 0.0),
///     Vec2::new(1.0, 1.0),
///     Vec2::new(0.0, 1.0),
/// ])?;
/// let mut coherence = Coherence::default();
/// let mut odometer = 0.0;
/// for k in 0..4 {
///     // The second square moves by 1e-3 a call, which the odometer counts.
///     let shift = Vec2::new(0.75 + 1e-3 * f64::from(k), 0.5);
///     odometer += 1e-3;
///     let coherent = contact_coherent(&square, &square, shift, odometer, &mut coherence);
///     let hinted = contact_hinted(&square, &square, shift, &mut CrossingHint::default());
///     assert_eq!(coherent, hinted);
/// }
/// # Ok(())
/// # }
/// ```
#[must_use]
pub fn contact_coherent(
    first: &ConvexPolygon,
    second: &ConvexPolygon,
    shift: Vec2,
    odometer_m: f64,
    coherence: &mut Coherence,
) -> Option<Contact> {
    let frame = Frame::new(first, second, shift);
    if let Some(edges) = coherence.hint.edges() {
        // A bound on the vertices' motion since the certificate was taken, the readings'
        // rounding included.
        let moved = odometer_m * (1.0 + ODOMETER_ROUNDING) - coherence.odometer_m;
        let result = if coherence.allowed_m - moved > coherence.per_tol * frame.tol {
            // Every test of the check is certain to pass: the same answer without them.
            frame.plain::<Contact, false, _>(edges, &mut ())
        } else {
            let mut least = Least(f64::INFINITY);
            let result = frame.plain::<Contact, true, _>(edges, &mut least);
            if result.is_ok() {
                *coherence = frame.certificate(least.0, coherence.hint, odometer_m);
            }
            result
        };
        match result {
            Ok(contact) => return Some(contact),
            // As in `hinted`: no other edges pass either.
            Err(Fail::Ring) => {
                *coherence = Coherence::default();
                return fallback(first, second, shift);
            }
            Err(Fail::Crossing) => {}
        }
    }
    let mut hint = coherence.hint;
    let contact = unhinted(first, second, shift, &mut hint);
    *coherence = Coherence::uncertified(hint);
    contact
}

/// [`overlap_hinted`], or [`contact_hinted`], as `O` says.
#[inline(always)]
fn hinted<O: Found>(
    first: &ConvexPolygon,
    second: &ConvexPolygon,
    shift: Vec2,
    hint: &mut CrossingHint,
) -> Option<O> {
    let frame = Frame::new(first, second, shift);
    if let Some(edges) = hint.edges() {
        match frame.plain::<O, true, _>(edges, &mut ()) {
            Ok(contact) => return Some(contact),
            // Both hinted crossings pass: they are the only ones that can (see the module's
            // docs), so no other edges pass either and the search would find these again.
            Err(Fail::Ring) => {
                *hint = CrossingHint::default();
                return fallback(first, second, shift);
            }
            Err(Fail::Crossing) => {}
        }
    }
    unhinted(first, second, shift, hint)
}

/// What the full check keeps of the sides it has passed: nothing (`()`), or the least
/// distance a certificate is made of ([`Least`]; see [`Coherence`]). It is given the
/// check's own values after its tests on them, so it changes none of its answers.
trait Tally {
    /// A crossing that passed, of the first's edge from `u0` to `u1` with the second's
    /// from `v0` to `v1`, with the sides `[s0, s1, r0, r1]` of `v0` and `v1` from the
    /// first's edge and of `u0` and `u1` from the second's.
    fn crossing(&mut self, u0: Vec2, u1: Vec2, v0: Vec2, v1: Vec2, sides: [f64; 4]);

    /// A ring vertex found inside the other polygon from a corner of it: further than
    /// `far` from every edge line not through the corner, and at side `σ` from the other
    /// edge there, from `e0` to `e1`, given as `(σ, e0, e1)` unless it is a crossing
    /// edge.
    fn corner(&mut self, far: f64, adjacent: Option<(f64, Vec2, Vec2)>);

    /// A ring vertex `p` found inside the polygon of `vertices`, moved by `shift`, from
    /// every edge line.
    fn every(&mut self, vertices: &[Vec2], shift: Vec2, p: Vec2);
}

impl Tally for () {
    #[inline(always)]
    fn crossing(&mut self, _: Vec2, _: Vec2, _: Vec2, _: Vec2, _: [f64; 4]) {}

    #[inline(always)]
    fn corner(&mut self, _: f64, _: Option<(f64, Vec2, Vec2)>) {}

    #[inline(always)]
    fn every(&mut self, _: &[Vec2], _: Vec2, _: Vec2) {}
}

/// The least distance over `λ` of the sides a full check passed (see [`Coherence`]).
struct Least(f64);

impl Tally for Least {
    #[inline(always)]
    fn crossing(&mut self, u0: Vec2, u1: Vec2, v0: Vec2, v1: Vec2, sides: [f64; 4]) {
        self.0 = smaller(self.0, crossing_margin(u0, u1, v0, v1, sides));
    }

    #[inline(always)]
    fn corner(&mut self, far: f64, adjacent: Option<(f64, Vec2, Vec2)>) {
        let bound = match adjacent {
            Some((sigma, e0, e1)) => smaller(far, sigma / (e1 - e0).length()),
            None => far,
        };
        self.0 = smaller(self.0, bound);
    }

    #[inline(always)]
    fn every(&mut self, vertices: &[Vec2], shift: Vec2, p: Vec2) {
        self.0 = smaller(self.0, least_distance(vertices, shift, p));
    }
}

/// The least distance of `p`, inside the polygon of `vertices` moved by `shift`, from its
/// edge lines, each side over its edge's length. Out of line: only a ring vertex that is
/// not next to a crossing, or not near an end of the crossed edge, needs it.
#[inline(never)]
fn least_distance(vertices: &[Vec2], shift: Vec2, p: Vec2) -> f64 {
    let mut start = vertices[vertices.len() - 1] + shift;
    let mut least = f64::INFINITY;
    for &end in vertices {
        let end = end + shift;
        least = smaller(least, side(start, end, p) / (end - start).length());
        start = end;
    }
    least
}

/// What the hinted overlap returns, built from the plain case's ring or taken from
/// [`overlap_shifted`]'s answer: the whole [`Overlap`], or its [`Contact`] part.
trait Found: Sized {
    /// What the ring adds up of its first moment: all of it, or nothing.
    type Moment: Moment;

    /// The answer from the plain case's `ring` about `entry` (relative to `origin`) to
    /// `exit`, with its `area`, unit `normal` and chord `length`.
    fn plain(
        ring: &Shoelace<Self::Moment>,
        area: f64,
        normal: Vec2,
        length: f64,
        entry: Vec2,
        exit: Vec2,
        origin: Vec2,
    ) -> Self;

    /// The answer from [`overlap_shifted`]'s.
    fn shifted(overlap: Overlap) -> Self;
}

impl Found for Overlap {
    type Moment = Vec2;

    #[inline(always)]
    fn plain(
        ring: &Shoelace<Vec2>,
        area: f64,
        normal: Vec2,
        length: f64,
        entry: Vec2,
        exit: Vec2,
        origin: Vec2,
    ) -> Self {
        Overlap {
            area,
            centroid: ring.moment / (3.0 * ring.twice_area) + entry + origin,
            normal,
            chord_length: length,
            chord_midpoint: (entry + exit) * 0.5 + origin,
            chord: Chord::Single {
                ends: [entry + origin, exit + origin],
            },
        }
    }

    #[inline(always)]
    fn shifted(overlap: Overlap) -> Self {
        overlap
    }
}

impl Found for Contact {
    type Moment = ();

    #[inline(always)]
    fn plain(
        _: &Shoelace<()>,
        area: f64,
        normal: Vec2,
        length: f64,
        entry: Vec2,
        exit: Vec2,
        origin: Vec2,
    ) -> Self {
        Contact {
            area,
            normal,
            chord_length: length,
            chord_midpoint: (entry + exit) * 0.5 + origin,
        }
    }

    #[inline(always)]
    fn shifted(overlap: Overlap) -> Self {
        overlap.into()
    }
}

/// [`overlap_hinted`] without a hint, or with one whose crossings fail: the search, then
/// the plain case from what it found, or the fallback. Kept out of line, so that the
/// hinted call, nearly every one, is the plain case inlined and little else; it sets up
/// its own frame (the same values), so that the hinted call need not keep its frame in
/// memory to pass it here.
#[inline(never)]
fn unhinted<O: Found>(
    first: &ConvexPolygon,
    second: &ConvexPolygon,
    shift: Vec2,
    hint: &mut CrossingHint,
) -> Option<O> {
    let frame = Frame::new(first, second, shift);
    if let Some(edges) = frame.search() {
        if let Ok(contact) = frame.plain::<O, true, _>(edges, &mut ()) {
            *hint = CrossingHint::at(edges);
            return Some(contact);
        }
    }
    *hint = CrossingHint::default();
    fallback(frame.first, frame.second, frame.shift)
}

/// [`overlap_shifted`], kept out of line: the rare fallback should not make every call
/// set up its stack frame.
#[cold]
#[inline(never)]
fn fallback<O: Found>(first: &ConvexPolygon, second: &ConvexPolygon, shift: Vec2) -> Option<O> {
    overlap_shifted(first, second, shift).map(O::shifted)
}

/// Which way a crossing goes: the second polygon's boundary entering the first, or leaving.
#[derive(Clone, Copy)]
enum Way {
    Entry,
    Exit,
}

/// Why [`Frame::plain`] turned four edges down.
#[derive(Clone, Copy)]
enum Fail {
    /// The entry or the exit edges do not cross properly (or are not edges at all).
    Crossing,
    /// Both cross properly, but the rest of the check fails (a ring vertex is not inside
    /// the other polygon by the margin, or the overlap is nearly a touch or chordless).
    Ring,
}

/// A side: `(end − start) × (p − start)`, positive when `p` is left of the line from
/// `start` to `end`.
#[inline]
fn side(start: Vec2, end: Vec2, p: Vec2) -> f64 {
    (end - start).cross(p - start)
}

/// The two polygons in coordinates relative to the first one's first vertex (as
/// [`overlap_shifted`] takes them), with the tests' margins. Every side is computed by
/// one expression, [`side`] with the edge's ends and the point from [`Frame::u`] and
/// [`Frame::v`], on every path, so that the same side has the same bits wherever it is
/// asked for (the crossing tests reuse the sides the search has computed, and the inside
/// tests those the crossing tests have).
struct Frame<'a> {
    first: &'a ConvexPolygon,
    second: &'a ConvexPolygon,
    /// The first's vertices.
    us: &'a [Vec2],
    /// The second's vertices, unshifted.
    vs: &'a [Vec2],
    shift: Vec2,
    origin: Vec2,
    offset: Vec2,
    /// Two edges that cross have starts closer than this (in each coordinate): the
    /// polygons' size, twice the sum of their radii.
    reach: f64,
    /// A side passes a test when it is beyond `±tol` (see [`MARGIN`]).
    tol: f64,
}

impl<'a> Frame<'a> {
    #[inline]
    fn new(first: &'a ConvexPolygon, second: &'a ConvexPolygon, shift: Vec2) -> Self {
        let us = first.vertices();
        let origin = us[0];
        let offset = shift - origin;
        let reach = 2.0 * (first.radius() + second.radius());
        let magnitude = larger(
            larger(origin.x.abs(), origin.y.abs()),
            larger(offset.x.abs(), offset.y.abs()),
        );
        Self {
            first,
            second,
            us,
            vs: second.vertices(),
            shift,
            origin,
            offset,
            reach,
            tol: MARGIN * reach * (magnitude + reach),
        }
    }

    /// The first polygon's vertex `i`.
    #[inline]
    fn u(&self, i: usize) -> Vec2 {
        self.us[i] - self.origin
    }

    /// The second polygon's vertex `j`, shifted.
    #[inline]
    fn v(&self, j: usize) -> Vec2 {
        self.vs[j] + self.offset
    }

    #[inline]
    fn n(&self) -> usize {
        self.us.len()
    }

    #[inline]
    fn m(&self) -> usize {
        self.vs.len()
    }

    /// The crossing point of the first's edge `a` with the second's edge `b`, if they cross
    /// properly the `way` given, beyond the margins; `tally` is given the sides of one
    /// that does.
    #[inline(always)]
    fn crossing<T: Tally>(&self, a: usize, b: usize, way: Way, tally: &mut T) -> Option<Vec2> {
        let (u0, u1) = (self.u(a), self.u(next(a, self.n())));
        let (v0, v1) = (self.v(b), self.v(next(b, self.m())));
        let (s0, s1) = (side(u0, u1, v0), side(u0, u1, v1));
        self.crossing_of(u0, u1, v0, v1, s0, s1, way, tally)
    }

    /// [`Frame::crossing`] for edges whose sides are certain to pass their tests (see
    /// [`Coherence`]): only the reach is tested, and the point is placed as there.
    #[inline(always)]
    fn crossing_certain(&self, a: usize, b: usize) -> Option<Vec2> {
        let (u0, u1) = (self.u(a), self.u(next(a, self.n())));
        let (v0, v1) = (self.v(b), self.v(next(b, self.m())));
        let (r0, r1) = (side(v0, v1, u0), side(v0, v1, u1));
        self.placed(u0, u1, v0, r0, r1)
    }

    /// The crossing point on the first's edge from `u0` to `u1` of the second's edge from
    /// `v0`, whose line has `u0` and `u1` at sides `r0` and `r1`, if the edges' starts are
    /// within reach (in each coordinate). One expression for every path, so the same bits.
    #[inline(always)]
    fn placed(&self, u0: Vec2, u1: Vec2, v0: Vec2, r0: f64, r1: f64) -> Option<Vec2> {
        let gap = v0 - u0;
        (larger(gap.x.abs(), gap.y.abs()) <= self.reach).then(|| u0 + (u1 - u0) * (r0 / (r0 - r1)))
    }

    /// The certificate from the least distance over `λ` of the sides of a full check that
    /// has just passed, `least`, at the odometer's reading `odometer_m` (see
    /// [`Coherence`]).
    #[inline]
    fn certificate(&self, least: f64, hint: CrossingHint, odometer_m: f64) -> Coherence {
        let unit = 1.0 / smaller(self.first.shortest_edge(), self.second.shortest_edge());
        Coherence {
            hint,
            allowed_m: least - MEASURED * self.tol * unit,
            per_tol: CERTAIN * unit,
            odometer_m,
        }
    }

    /// [`Frame::crossing`] of the edges from `u0` to `u1` and from `v0` to `v1`, given the
    /// sides `s0` and `s1` of `v0` and `v1` from the first's edge.
    ///
    /// The point is placed along the first's edge, by the sides `r0`, `r1` of its ends from
    /// the second's edge. Placed along the second's edge instead (by `s0`, `s1`), the same
    /// crossing comes out differently by rounding where the edges are nearly parallel, and
    /// the chord from such points is measurably less consistent with the area's gradient:
    /// in dem-core's conservative packing test (frictionless, the force the gradient of
    /// Y·h·A²/(2·L_c·ℓ₀)) Omelyan's energy error over 1 ms then stopped falling as dt²
    /// (3.0, 2.5, 0.59, 0.15 pJ at dt = 1, 0.5, 0.25, 0.125 µs), where along the first's
    /// edge it is 7.5, 1.0, 0.12, 0.039 pJ. Where the point is put decides nothing: the
    /// tests above are on the sides alone.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn crossing_of<T: Tally>(
        &self,
        u0: Vec2,
        u1: Vec2,
        v0: Vec2,
        v1: Vec2,
        s0: f64,
        s1: f64,
        way: Way,
        tally: &mut T,
    ) -> Option<Vec2> {
        let t = self.tol;
        let first_sides = match way {
            Way::Entry => s0 < -t && s1 > t,
            Way::Exit => s0 > t && s1 < -t,
        };
        if !first_sides {
            return None;
        }
        let (r0, r1) = (side(v0, v1, u0), side(v0, v1, u1));
        let second_sides = match way {
            Way::Entry => r0 > t && r1 < -t,
            Way::Exit => r0 < -t && r1 > t,
        };
        if !second_sides {
            return None;
        }
        tally.crossing(u0, u1, v0, v1, [s0, s1, r0, r1]);
        self.placed(u0, u1, v0, r0, r1)
    }

    /// Whether `p` lies inside every edge line of the first polygon (`second` false) or of
    /// the second, beyond the margin, but the edges `known` and `known_too` (`p`'s side of
    /// which the crossing tests have passed, with the same bits; any index at or past the
    /// polygon's vertex count for none). With two distinct known edges (both ends of a
    /// one-vertex arc) only `known` is skipped: testing the other's side again costs less
    /// than carrying two skips through the loop.
    #[inline]
    fn inside(&self, second: bool, p: Vec2, known: usize, known_too: usize) -> bool {
        // The first's vertices are taken relative to its first vertex, the second's
        // shifted: `v − origin` is `v + (−origin)`, bit for bit.
        let (vertices, shift) = if second {
            (self.vs, self.offset)
        } else {
            (self.us, -self.origin)
        };
        inside(vertices, shift, self.tol, p, known, known_too)
    }

    /// [`Frame::inside`] for a ring vertex `p` beside a crossing on edge `edge` of the
    /// polygon it is tested against (the first when `second` is false), whose ends the
    /// frame puts at `start` and `end`; `known` and `known_too` as for
    /// [`Frame::inside`], one of them `edge`. The same answer, found cheaply when `p` is
    /// near an end of `edge`.
    ///
    /// **Why only two edges need a side there.** Say `p` is within `r` of the corner `c`
    /// (`start` or `end`), `r` its clearance `γ_c` (its distance from every edge line not
    /// through it) less an allowance. Every side the full test computes from an edge `k`
    /// not through `c` is then beyond `tol`, so only the two edges at `c` are tested (less
    /// a known one): the same boolean. The allowance makes that hold in floating point.
    /// The polygon in the frame lies within `η` of an exact similar copy whose clearances
    /// are within `drift` of the cached ones (`η` is its drift plus the world and frame
    /// roundings, a few `ε·(M + D)`, under 0.007·tol/D; see [`MARGIN`]). Of that copy, `p`
    /// is more than `γ_c − drift − |p − c| − η` inside the line of edge `k`, so the exact
    /// side of `p` from the frame's edge `k` (a cross product with the edge, no longer than
    /// `D`, of `p` less its start, within `2D`) is beyond `e_min` times that, less `5ηD`;
    /// the computed side differs from the exact one by less than `10ε·D²`, under
    /// 0.011·tol. So the side passes when `|p − c| < γ_c − (1.06·tol + 7·drift·D)/e_min`,
    /// `e_min` the shortest edge. The test asks for `|p − c|` (rounded by 3ε of itself)
    /// below `γ_c·(1 − 1e-9) − (4·tol + 8·drift·D)/e_min`, which implies it. Otherwise the
    /// full test runs.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn inside_beside<T: Tally>(
        &self,
        second: bool,
        p: Vec2,
        known: usize,
        known_too: usize,
        edge: usize,
        start: Vec2,
        end: Vec2,
        tally: &mut T,
    ) -> bool {
        let (polygon, vertices, shift) = if second {
            (self.second, self.vs, self.offset)
        } else {
            (self.first, self.us, -self.origin)
        };
        let slack = (CLEARANCE_SLACK * self.tol + 8.0 * self.reach * polygon.drift())
            / polygon.shortest_edge();
        let count = vertices.len();
        let other = if known == edge { known_too } else { known };
        // Of every edge line not through the corner, `p` is further than the corner's
        // clearance less its drift and `p`'s distance (see `Coherence`).
        let far =
            |corner: usize, distance: f64| polygon.clearance(corner) - polygon.drift() - distance;
        let to_start = (p - start).length();
        if to_start < polygon.clearance(edge) * (1.0 - 1e-9) - slack {
            let before = if edge == 0 { count - 1 } else { edge - 1 };
            if before == other {
                tally.corner(far(edge, to_start), None);
                return true;
            }
            let e0 = vertices[before] + shift;
            let sigma = side(e0, start, p);
            tally.corner(far(edge, to_start), Some((sigma, e0, start)));
            return sigma > self.tol;
        }
        let after = next(edge, count);
        let to_end = (p - end).length();
        if to_end < polygon.clearance(after) * (1.0 - 1e-9) - slack {
            if after == other {
                tally.corner(far(after, to_end), None);
                return true;
            }
            let e1 = vertices[next(after, count)] + shift;
            let sigma = side(end, e1, p);
            tally.corner(far(after, to_end), Some((sigma, end, e1)));
            return sigma > self.tol;
        }
        self.inside_tallied(second, p, known, known_too, tally)
    }

    /// [`Frame::inside`], and when it passes, `tally` given `p`'s distances from every edge.
    #[inline(always)]
    fn inside_tallied<T: Tally>(
        &self,
        second: bool,
        p: Vec2,
        known: usize,
        known_too: usize,
        tally: &mut T,
    ) -> bool {
        let inside = self.inside(second, p, known, known_too);
        if inside {
            let (vertices, shift) = if second {
                (self.vs, self.offset)
            } else {
                (self.us, -self.origin)
            };
            tally.every(vertices, shift, p);
        }
        inside
    }

    /// The overlap from the four `edges`, or why not: they are not the plain case's
    /// crossings, or they are but the overlap is not clearly the plain case (the caller
    /// then asks [`overlap_shifted`]).
    ///
    /// With `VERIFY` false the crossing and inside tests, certain to pass (see
    /// [`Coherence`]), are not computed; everything else is, by the same expressions.
    /// With `VERIFY` true, `tally` is given the sides the tests passed.
    #[inline(always)]
    fn plain<O: Found, const VERIFY: bool, T: Tally>(
        &self,
        edges: Edges,
        tally: &mut T,
    ) -> Result<O, Fail> {
        let [a_in, b_in, a_out, b_out] = edges;
        let (n, m) = (self.n(), self.m());
        if a_in >= n || a_out >= n || b_in >= m || b_out >= m {
            return Err(Fail::Crossing);
        }
        let (entry, exit) = if VERIFY {
            (
                self.crossing(a_in, b_in, Way::Entry, tally),
                self.crossing(a_out, b_out, Way::Exit, tally),
            )
        } else {
            (
                self.crossing_certain(a_in, b_in),
                self.crossing_certain(a_out, b_out),
            )
        };
        let entry = entry.ok_or(Fail::Crossing)?;
        let exit = exit.ok_or(Fail::Crossing)?;

        // The ring about the entry point, each vertex checked as it is added. Each loop
        // visits distinct vertices, so it ends within a lap. The crossing tests have
        // passed the sides of the first vertex of each arc from the crossing edge before
        // it (`s1` of the entry, `r1` of the exit) and of the last from the one after
        // (`s0` of the exit, `r0` of the entry), with the same bits as the inside tests
        // would compute; those edges are skipped unless the vertex is not at that end.
        let mut ring = Shoelace::<O::Moment>::default();
        // The first vertex of each arc is taken apart from the rest: it is nearly always
        // the only one.
        if b_in != b_out {
            let mut j = next(b_in, m);
            let w = self.v(j);
            let known_too = if j == b_out { a_out } else { NONE };
            let (start, end) = (self.u(a_in), self.u(next(a_in, n)));
            if VERIFY && !self.inside_beside(false, w, a_in, known_too, a_in, start, end, tally) {
                return Err(Fail::Ring);
            }
            ring.add(w - entry);
            while j != b_out {
                j = next(j, m);
                let w = self.v(j);
                let inside = if !VERIFY {
                    true
                } else if j == b_out {
                    let (start, end) = (self.u(a_out), self.u(next(a_out, n)));
                    self.inside_beside(false, w, NONE, a_out, a_out, start, end, tally)
                } else {
                    self.inside_tallied(false, w, NONE, NONE, tally)
                };
                if !inside {
                    return Err(Fail::Ring);
                }
                ring.add(w - entry);
            }
        }
        ring.add(exit - entry);
        if a_out != a_in {
            let mut i = next(a_out, n);
            let w = self.u(i);
            let known_too = if i == a_in { b_in } else { NONE };
            let (start, end) = (self.v(b_out), self.v(next(b_out, m)));
            if VERIFY && !self.inside_beside(true, w, b_out, known_too, b_out, start, end, tally) {
                return Err(Fail::Ring);
            }
            ring.add(w - entry);
            while i != a_in {
                i = next(i, n);
                let w = self.u(i);
                let inside = if !VERIFY {
                    true
                } else if i == a_in {
                    let (start, end) = (self.v(b_in), self.v(next(b_in, m)));
                    self.inside_beside(true, w, NONE, b_in, b_in, start, end, tally)
                } else {
                    self.inside_tallied(true, w, NONE, NONE, tally)
                };
                if !inside {
                    return Err(Fail::Ring);
                }
                ring.add(w - entry);
            }
        }
        ring.add(Vec2::ZERO);

        let area = 0.5 * ring.twice_area;
        let size = ring.size_squared.sqrt();
        let magnitude = larger(self.origin.x.abs(), self.origin.y.abs());
        // Within a few times the touch threshold, `overlap_shifted` (whose ring and size
        // round differently) decides whether this is a touch; so it does for a chord
        // short enough that its clipped ring might hold no long edge of one polygon.
        if area <= 4.0 * TOUCH_THICKNESS * size * (size + magnitude) {
            return Err(Fail::Ring);
        }
        let chord = exit - entry;
        let length_squared = chord.length_squared();
        if length_squared <= 1e-20 * smaller(self.first.area(), self.second.area())
            || length_squared <= 1e-24 * ring.size_squared
        {
            return Err(Fail::Ring);
        }
        let length = length_squared.sqrt();
        Ok(O::plain(
            &ring,
            area,
            chord.perp() / length,
            length,
            entry,
            exit,
            self.origin,
        ))
    }

    /// Proposes the four edges: the first entry and the first exit found, taking the
    /// first's edges from the one into its vertex furthest toward the second polygon.
    /// `None` when it finds no entry or no exit, or an edge line with the whole second
    /// polygon outside or on it (then no four edges pass [`Frame::plain`]'s check: a
    /// vertex of the second would have to pass inside that line, or the first would have
    /// to hold a vertex inside the second by the margin, and with it a disc reaching over
    /// the line). The sides the crossing tests need from the first's edge are the ones
    /// computed here (the same expression, so the same bits), so the search finds every
    /// pair of edges that [`Frame::crossing`] passes.
    fn search(&self) -> Option<Edges> {
        let (n, m) = (self.n(), self.m());
        let toward = self.second.centroid() + self.shift - self.first.centroid();
        let front = furthest(self.us, toward);
        let t = self.tol;
        // The entry's and the exit's edges, `NONE` until found.
        let (mut entry, mut exit) = ([NONE; 2], [NONE; 2]);
        let mut a = if front == 0 { n - 1 } else { front - 1 };
        for _ in 0..n {
            let (start, end) = (self.u(a), self.u(next(a, n)));
            let mut v0 = self.v(m - 1);
            let mut before = side(start, end, v0);
            let mut any_inside = false;
            for (j, &v1) in self.vs.iter().enumerate() {
                let v1 = v1 + self.offset;
                let here = side(start, end, v1);
                any_inside |= here > 0.0;
                // `crossing_of` asks these signs first; they are only tested here to keep
                // the common case (no sign change) short.
                if before < -t && here > t {
                    if entry[0] == NONE
                        && self
                            .crossing_of(start, end, v0, v1, before, here, Way::Entry, &mut ())
                            .is_some()
                    {
                        entry = [a, if j == 0 { m - 1 } else { j - 1 }];
                        if exit[0] != NONE {
                            return Some([entry[0], entry[1], exit[0], exit[1]]);
                        }
                    }
                } else if before > t
                    && here < -t
                    && exit[0] == NONE
                    && self
                        .crossing_of(start, end, v0, v1, before, here, Way::Exit, &mut ())
                        .is_some()
                {
                    exit = [a, if j == 0 { m - 1 } else { j - 1 }];
                    if entry[0] != NONE {
                        return Some([entry[0], entry[1], exit[0], exit[1]]);
                    }
                }
                (v0, before) = (v1, here);
            }
            if !any_inside {
                return None;
            }
            a = next(a, n);
        }
        None
    }
}

/// The least of the distances of the crossing edges' ends from the other's line, each
/// over its `λ` (see [`Coherence`]), for the first's edge from `u0` to `u1` and the
/// second's from `v0` to `v1`, which cross properly, with the sides `[s0, s1, r0, r1]`
/// of `v0` and `v1` from the first's and of `u0` and `u1` from the second's. For the side
/// `σ` of an end from the edge `E`, with `σ'` that of the other end and `E'` their edge,
/// the distance `|σ|/|E|` over `λ = 1 + LEVER·|E'|·|σ|/((|σ| + |σ'|)·|E|)` is
/// `|σ|·(|σ| + |σ'|)/(|E|·(|σ| + |σ'|) + LEVER·|E'|·|σ|)`.
#[inline]
fn crossing_margin(u0: Vec2, u1: Vec2, v0: Vec2, v1: Vec2, sides: [f64; 4]) -> f64 {
    let [s0, s1, r0, r1] = sides.map(f64::abs);
    let (first, second) = ((u1 - u0).length(), (v1 - v0).length());
    let (s, r) = (s0 + s1, r0 + r1);
    let (ks, kr) = (first * s, second * r);
    let (ls, lr) = (LEVER * second, LEVER * first);
    smaller(
        smaller(s0 * s / (ks + ls * s0), s1 * s / (ks + ls * s1)),
        smaller(r0 * r / (kr + lr * r0), r1 * r / (kr + lr * r1)),
    )
}

/// [`Frame::inside`] for the polygon with `vertices`, moved by `shift`, and the margin
/// `tol`: out of line and given its values, so that the hinted call need not keep its
/// frame in memory for it.
#[inline(never)]
fn inside(
    vertices: &[Vec2],
    shift: Vec2,
    tol: f64,
    p: Vec2,
    known: usize,
    known_too: usize,
) -> bool {
    let count = vertices.len();
    let both = known < count && known_too < count && known != known_too;
    let known = if both { known } else { known.min(known_too) };
    // Edge `k − 1` (edge `count − 1` for `k = 0`) ends at vertex `k`.
    let skip = if known < count {
        next(known, count)
    } else {
        usize::MAX
    };
    let mut start = vertices[count - 1] + shift;
    vertices.iter().enumerate().all(|(k, &end)| {
        let end = end + shift;
        let pass = k == skip || side(start, end, p) > tol;
        start = end;
        pass
    })
}

/// Twice the area, the first moment times six (as `M` keeps it) and the largest squared
/// distance from the start of a ring whose first vertex is the origin, vertex by vertex.
#[derive(Default)]
struct Shoelace<M> {
    twice_area: f64,
    moment: M,
    size_squared: f64,
    last: Vec2,
}

/// A ring's first moment times six, added up edge by edge: `Vec2` keeps it, `()` does not.
trait Moment: Default {
    /// Adds the edge from `p` to `q`, whose cross product is `cross`.
    fn add(&mut self, p: Vec2, q: Vec2, cross: f64);
}

impl Moment for Vec2 {
    #[inline(always)]
    fn add(&mut self, p: Vec2, q: Vec2, cross: f64) {
        *self += (p + q) * cross;
    }
}

impl Moment for () {
    #[inline(always)]
    fn add(&mut self, _: Vec2, _: Vec2, _: f64) {}
}

impl<M: Moment> Shoelace<M> {
    #[inline]
    fn add(&mut self, q: Vec2) {
        let p = self.last;
        let cross = p.cross(q);
        self.twice_area += cross;
        self.moment.add(p, q, cross);
        self.size_squared = larger(self.size_squared, q.length_squared());
        self.last = q;
    }
}

/// The index after `k` in a cycle of `n`.
#[inline]
fn next(k: usize, n: usize) -> usize {
    if k + 1 == n { 0 } else { k + 1 }
}

/// The larger of `a` and `b` (either if they are equal; the arguments are never NaN
/// here, so this is `f64::max` without its NaN handling).
#[inline]
fn larger(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// The smaller of `a` and `b`, as [`larger`] the larger.
#[inline]
fn smaller(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}
