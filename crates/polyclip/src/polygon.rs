//! `ConvexPolygon`: a validated, counter-clockwise, strictly convex vertex list, with its
//! area, centroid, polar moment, perimeter, bounding box and rigid motions.

use std::sync::Arc;

use crate::{PolygonError, Vec2};

/// The most vertices a [`ConvexPolygon`] may have. The clipper's buffers are sized for
/// two of them (a convex n-gon ∩ m-gon has at most n + m vertices), so no call allocates.
/// Voronoi cells of jittered grids have 4 to about 10.
pub const MAX_VERTICES: usize = 32;

/// How close two vertices, or how straight a turn, must be to be merged on construction.
///
/// Both are relative: distances to the polygon's size (the diagonal of its bounding box),
/// turns to the product of the two edges' lengths (the sine of the turning angle).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Consecutive vertices closer than this times the polygon's size are one vertex.
    /// Default 1e-12.
    pub merge_distance: f64,
    /// A vertex whose turning angle has a sine below this (and that does not double back)
    /// lies on the edge through its neighbours and is dropped. Default 1e-12.
    pub collinear_sine: f64,
}

impl Tolerances {
    /// The defaults, as a constant.
    pub const DEFAULT: Self = Self {
        merge_distance: 1e-12,
        collinear_sine: 1e-12,
    };
}

impl Default for Tolerances {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The corner with the least coordinates.
    pub min: Vec2,
    /// The corner with the greatest coordinates.
    pub max: Vec2,
}

impl Aabb {
    /// Whether the two boxes share a point (closed boxes: touching counts).
    #[inline]
    #[must_use]
    pub fn intersects(&self, other: &Self) -> bool {
        self.min.x <= other.max.x
            && other.min.x <= self.max.x
            && self.min.y <= other.max.y
            && other.min.y <= self.max.y
    }

    /// The box moved by `offset`.
    #[inline]
    #[must_use]
    pub fn translated(&self, offset: Vec2) -> Self {
        Self {
            min: self.min + offset,
            max: self.max + offset,
        }
    }
}

/// A strictly convex polygon with at least 3 and at most [`MAX_VERTICES`] vertices,
/// counter-clockwise, first vertex not repeated.
///
/// Construction validates: finite coordinates; duplicate and collinear vertices merged
/// ([`Tolerances`]); clockwise input reversed; every remaining turn strictly
/// counter-clockwise and the boundary winding once. Rigid motions and scaling keep these
/// properties, so they do not validate again.
///
/// # Examples
///
/// ```
/// # fn main() -> Result<(), polyclip::PolygonError> {
/// use polyclip::{ConvexPolygon, Vec2};
///
/// // A clockwise unit square with a duplicate and a collinear vertex.
/// let square = ConvexPolygon::new(vec![
///     Vec2::new(0.0, 0.0),
///     Vec2::new(0.0, 1.0),
///     Vec2::new(1.0, 1.0),
///     Vec2::new(1.0, 1.0),
///     Vec2::new(1.0, 0.5),
///     Vec2::new(1.0, 0.0),
/// ])?;
/// assert_eq!(square.vertex_count(), 4);
/// assert_eq!(square.area(), 1.0);
/// assert_eq!(square.centroid(), Vec2::new(0.5, 0.5));
/// assert!((square.polar_moment() - 1.0 / 6.0).abs() < 1e-15);
/// # Ok(())
/// # }
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "Vec<Vec2>", into = "Vec<Vec2>"))]
pub struct ConvexPolygon {
    vertices: Vec<Vec2>,
    /// For each vertex, its distance to the nearest line of an edge not incident to it:
    /// points closer than that to the vertex lie inside every such edge. The overlap
    /// uses it to stop early; rigid motions keep it, scaling scales it. Shared: moved
    /// copies point to the same list, so that [`ConvexPolygon::transform_into`] need not
    /// copy it.
    clearance: Arc<[f64]>,
    /// The area and centroid, computed once: the contact law asks for them per contact.
    area: f64,
    centroid: Vec2,
    /// The largest distance from the centroid to a vertex (at most the diameter, and at
    /// least half of it). Rigid motions keep it, scaling scales it;
    /// the hinted overlap sizes its rounding margins by it.
    radius: f64,
    /// The length of the shortest edge. Rigid motions keep it, scaling scales it; the
    /// hinted overlap's inside test sizes the rounding margin of its clearance by it.
    shortest_edge: f64,
    /// A bound (m) on how far each vertex lies, and each clearance differs, from those of
    /// an exact similar copy of the polygon as validated: the rounding of the clearances'
    /// computation and of every rigid motion and scaling since, summed (see
    /// [`motion_rounding`]). The hinted overlap's inside test allows for it.
    drift: f64,
}

impl ConvexPolygon {
    /// Validates `vertices` (either orientation) with the default [`Tolerances`].
    ///
    /// # Errors
    ///
    /// [`PolygonError::NonFinite`], [`PolygonError::TooFewVertices`],
    /// [`PolygonError::TooManyVertices`] or [`PolygonError::NotConvex`], naming the
    /// offending vertex by its index in `vertices`.
    pub fn new(vertices: Vec<Vec2>) -> Result<Self, PolygonError> {
        Self::with_tolerances(vertices, &Tolerances::DEFAULT)
    }

    /// Validates `vertices` (either orientation) with the given merge tolerances.
    ///
    /// # Errors
    ///
    /// As [`ConvexPolygon::new`].
    pub fn with_tolerances(
        vertices: Vec<Vec2>,
        tolerances: &Tolerances,
    ) -> Result<Self, PolygonError> {
        validate(vertices, tolerances).map(Self::from_valid)
    }

    /// A polygon of vertices already validated, with its clearances.
    fn from_valid(vertices: Vec<Vec2>) -> Self {
        let n = vertices.len();
        // Each edge line as a unit inward normal and the edge's start: the distance of a
        // point from it is one dot product.
        let lines: Vec<(Vec2, Vec2)> = (0..n)
            .map(|j| {
                let (a, b) = (vertices[j], vertices[(j + 1) % n]);
                ((b - a).perp() / (b - a).length(), a)
            })
            .collect();
        let clearance = (0..n)
            .map(|i| {
                // Edge j runs from vertex j to vertex j + 1; those at i are i − 1 and i.
                let before = (i + n - 1) % n;
                lines
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i && j != before)
                    .map(|(_, &(normal, a))| normal.dot(vertices[i] - a))
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        let (area, centroid) = (area_of(&vertices), centroid_of(&vertices));
        let radius = vertices
            .iter()
            .map(|&v| (v - centroid).length())
            .fold(0.0, f64::max);
        let shortest_edge = (0..n)
            .map(|j| (vertices[(j + 1) % n] - vertices[j]).length())
            .fold(f64::INFINITY, f64::min);
        Self {
            vertices,
            clearance,
            area,
            centroid,
            radius,
            shortest_edge,
            // A clearance is a dot product of a unit normal (within 3ε of its direction and
            // length) with a difference of vertices no longer than 2·radius, each rounded
            // by ε/2: off by less than about 11ε·radius.
            drift: 16.0 * f64::EPSILON * radius,
        }
    }

    /// The distance from vertex `i` to the nearest line of an edge not incident to it.
    #[inline]
    pub(crate) fn clearance(&self, i: usize) -> f64 {
        self.clearance[i]
    }

    /// The largest distance from the centroid to a vertex (twice it bounds the distance
    /// between any two points of the polygon).
    #[inline]
    pub(crate) fn radius(&self) -> f64 {
        self.radius
    }

    /// The length of the shortest edge.
    #[inline]
    pub(crate) fn shortest_edge(&self) -> f64 {
        self.shortest_edge
    }

    /// The rounding the vertices and clearances carry (see the field's docs).
    #[inline]
    pub(crate) fn drift(&self) -> f64 {
        self.drift
    }

    /// The vertices, counter-clockwise.
    #[inline]
    #[must_use]
    pub fn vertices(&self) -> &[Vec2] {
        &self.vertices
    }

    /// The number of vertices (and of edges).
    #[inline]
    #[must_use]
    pub fn vertex_count(&self) -> usize {
        self.vertices.len()
    }

    /// The vertices as a list, consuming the polygon.
    #[must_use]
    pub fn into_vertices(self) -> Vec<Vec2> {
        self.vertices
    }

    /// The area (shoelace formula about the first vertex, so that the sum is of small
    /// terms wherever the polygon lies; computed on construction).
    #[inline]
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The centroid, the centre of area (computed on construction and carried through
    /// rigid motions).
    #[inline]
    #[must_use]
    pub fn centroid(&self) -> Vec2 {
        self.centroid
    }

    /// The polar moment of area about the centroid, ∫|r − c|² dA (m⁴); times ρ·h it is
    /// the polar moment of inertia of a plate of density ρ and thickness h.
    #[must_use]
    pub fn polar_moment(&self) -> f64 {
        let c = self.centroid();
        let mut sum = 0.0;
        let mut prev = self.vertices[self.vertices.len() - 1] - c;
        for &v in &self.vertices {
            let a = v - c;
            sum += prev.cross(a) * (prev.length_squared() + prev.dot(a) + a.length_squared());
            prev = a;
        }
        sum / 12.0
    }

    /// The perimeter.
    #[must_use]
    pub fn perimeter(&self) -> f64 {
        let mut prev = self.vertices[self.vertices.len() - 1];
        let mut sum = 0.0;
        for &v in &self.vertices {
            sum += (v - prev).length();
            prev = v;
        }
        sum
    }

    /// The radius of the disc of the same area, √(A/π) (paper Eq. 3's r).
    #[must_use]
    pub fn equivalent_radius(&self) -> f64 {
        (self.area() / std::f64::consts::PI).sqrt()
    }

    /// The axis-aligned bounding box.
    #[must_use]
    pub fn bounding_box(&self) -> Aabb {
        bounding_box_of(&self.vertices)
    }

    /// Whether `point` lies inside or on the boundary.
    #[must_use]
    pub fn contains(&self, point: Vec2) -> bool {
        let mut prev = self.vertices[self.vertices.len() - 1];
        self.vertices.iter().all(|&v| {
            let inside = (v - prev).cross(point - prev) >= 0.0;
            prev = v;
            inside
        })
    }

    /// The polygon moved by `offset`.
    #[must_use]
    pub fn translated(&self, offset: Vec2) -> Self {
        let centroid = self.centroid + offset;
        Self {
            vertices: self.vertices.iter().map(|&v| v + offset).collect(),
            clearance: Arc::clone(&self.clearance),
            area: self.area,
            centroid,
            radius: self.radius,
            shortest_edge: self.shortest_edge,
            drift: self.drift + motion_rounding(self.centroid, centroid, self.radius),
        }
    }

    /// The polygon turned counter-clockwise by `angle` (radians) about `pivot`.
    #[must_use]
    pub fn rotated(&self, angle: f64, pivot: Vec2) -> Self {
        let (sin, cos) = angle.sin_cos();
        let centroid = pivot + (self.centroid - pivot).rotate(cos, sin);
        Self {
            vertices: self
                .vertices
                .iter()
                .map(|&v| pivot + (v - pivot).rotate(cos, sin))
                .collect(),
            clearance: Arc::clone(&self.clearance),
            area: self.area,
            centroid,
            radius: self.radius,
            shortest_edge: self.shortest_edge,
            drift: self.drift + motion_rounding(self.centroid - pivot, centroid, self.radius),
        }
    }

    /// Writes into `out` this polygon turned about the origin by the angle whose cosine
    /// and sine are given, then moved by `offset`: the body-to-world map of a rigid body
    /// whose body frame has its origin at the centroid. Reuses `out`'s allocation.
    /// `(cos, sin)` is a unit pair up to rounding, as [`f64::sin_cos`] gives: the area,
    /// radius and clearances are carried over unchanged. Always inlined: an engine calls it
    /// for every body at every force evaluation (dem-core's refresh of its world polygons
    /// takes 8 % fewer instructions with it inlined).
    #[inline(always)]
    pub fn transform_into(&self, cos: f64, sin: f64, offset: Vec2, out: &mut Self) {
        let turned = |&v: &Vec2| offset + v.rotate(cos, sin);
        if out.vertices.len() == self.vertices.len() {
            // Overwritten in place (nearly always `out` is a moved copy of this polygon).
            for (o, v) in out.vertices.iter_mut().zip(&self.vertices) {
                *o = turned(v);
            }
        } else {
            out.vertices.clear();
            out.vertices.extend(self.vertices.iter().map(turned));
        }
        // Nearly always `out` is a moved copy of this polygon, sharing its clearances.
        if !Arc::ptr_eq(&out.clearance, &self.clearance) {
            out.clearance = Arc::clone(&self.clearance);
        }
        out.area = self.area;
        out.centroid = offset + self.centroid.rotate(cos, sin);
        out.radius = self.radius;
        out.shortest_edge = self.shortest_edge;
        out.drift = self.drift + motion_rounding(self.centroid, out.centroid, self.radius);
    }

    /// The polygon scaled by `factor` about its centroid.
    ///
    /// # Errors
    ///
    /// [`PolygonError::BadScale`] unless `factor` is finite and positive.
    pub fn scaled(&self, factor: f64) -> Result<Self, PolygonError> {
        if !(factor.is_finite() && factor > 0.0) {
            return Err(PolygonError::BadScale { factor });
        }
        let c = self.centroid();
        Ok(Self {
            vertices: self
                .vertices
                .iter()
                .map(|&v| c + (v - c) * factor)
                .collect(),
            clearance: self.clearance.iter().map(|&d| d * factor).collect(),
            area: self.area * factor * factor,
            centroid: c,
            radius: self.radius * factor,
            shortest_edge: self.shortest_edge * factor,
            // The old rounding scales; the new includes the clearances' (ε/2 of each).
            drift: self.drift * factor + motion_rounding(c, c, self.radius * factor),
        })
    }
}

impl TryFrom<Vec<Vec2>> for ConvexPolygon {
    type Error = PolygonError;

    fn try_from(vertices: Vec<Vec2>) -> Result<Self, PolygonError> {
        Self::new(vertices)
    }
}

impl From<ConvexPolygon> for Vec<Vec2> {
    fn from(polygon: ConvexPolygon) -> Self {
        polygon.vertices
    }
}

/// The sum of the coordinates' magnitudes (a bound on either, cheaper than the larger).
#[inline]
fn magnitude(p: Vec2) -> f64 {
    p.x.abs() + p.y.abs()
}

/// A bound (m) on what one rigid motion or scaling adds to a polygon's drift: each vertex
/// is a vector no longer than `|from| + radius` turned or scaled (its rounding ε/2 of the
/// vector per difference, sum or product, some 3ε for a turn by a rounded sine and cosine)
/// plus an offset, the sum no further than `|to| + radius` from the origin (rounded by ε/2
/// of it); a scaled clearance, at most 2·radius, is rounded by ε/2 of itself. That is less
/// than 6.4ε·(|from| + radius) + 0.7ε·(|to| + radius), which this more than covers
/// (`radius` after the motion, a magnitude the sum of the coordinates' magnitudes).
#[inline]
fn motion_rounding(from: Vec2, to: Vec2, radius: f64) -> f64 {
    8.0 * f64::EPSILON * (magnitude(from) + magnitude(to) + 2.0 * radius)
}

/// The signed area of a closed vertex ring (positive counter-clockwise), about its first
/// vertex.
pub(crate) fn area_of(ring: &[Vec2]) -> f64 {
    let Some(&origin) = ring.first() else {
        return 0.0;
    };
    let mut sum = 0.0;
    let mut prev = ring[ring.len() - 1] - origin;
    for &v in ring {
        let a = v - origin;
        sum += prev.cross(a);
        prev = a;
    }
    0.5 * sum
}

/// The centroid of a closed counter-clockwise ring of positive area, about its first
/// vertex.
pub(crate) fn centroid_of(ring: &[Vec2]) -> Vec2 {
    let origin = ring[0];
    let (mut twice_area, mut moment) = (0.0, Vec2::ZERO);
    let mut prev = ring[ring.len() - 1] - origin;
    for &v in ring {
        let a = v - origin;
        let cross = prev.cross(a);
        twice_area += cross;
        moment += (prev + a) * cross;
        prev = a;
    }
    origin + moment / (3.0 * twice_area)
}

pub(crate) fn bounding_box_of(ring: &[Vec2]) -> Aabb {
    let first = ring[0];
    let (min, max) = ring
        .iter()
        .fold((first, first), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    Aabb { min, max }
}

/// The validation of [`ConvexPolygon::with_tolerances`]. Works on (vertex, caller index)
/// pairs so that errors name the caller's vertex.
fn validate(vertices: Vec<Vec2>, tolerances: &Tolerances) -> Result<Vec<Vec2>, PolygonError> {
    if let Some((index, v)) = vertices.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(PolygonError::NonFinite {
            index,
            x: v.x,
            y: v.y,
        });
    }
    if vertices.len() < 3 {
        return Err(PolygonError::TooFewVertices {
            count: vertices.len(),
        });
    }
    let not_convex = |(index, v): (usize, Vec2)| PolygonError::NotConvex {
        index,
        x: v.x,
        y: v.y,
    };
    let mut ring: Vec<(usize, Vec2)> = vertices.iter().copied().enumerate().collect();
    if area_of(&vertices) < 0.0 {
        ring.reverse();
    }
    let bounds = bounding_box_of(&vertices);
    let size = (bounds.max - bounds.min).length();
    let merge = tolerances.merge_distance * size;

    // Drop each vertex that repeats its predecessor, going round until none does.
    let mut i = 0;
    while ring.len() > 1 && i < ring.len() {
        let prev = ring[(i + ring.len() - 1) % ring.len()].1;
        if (ring[i].1 - prev).length() <= merge {
            ring.remove(i);
        } else {
            i += 1;
        }
    }
    // Drop each vertex on the straight line through its neighbours; one that doubles
    // back is a reflex spike, not a collinear point.
    let mut changed = true;
    while changed && ring.len() >= 3 {
        changed = false;
        let mut i = 0;
        while ring.len() >= 3 && i < ring.len() {
            let n = ring.len();
            let (prev, here, next) = (ring[(i + n - 1) % n].1, ring[i].1, ring[(i + 1) % n].1);
            let (e1, e2) = (here - prev, next - here);
            if e1.cross(e2).abs() <= tolerances.collinear_sine * e1.length() * e2.length() {
                if e1.dot(e2) < 0.0 {
                    return Err(not_convex(ring[i]));
                }
                ring.remove(i);
                changed = true;
            } else {
                i += 1;
            }
        }
    }
    if ring.len() < 3 {
        return Err(PolygonError::TooFewVertices { count: ring.len() });
    }
    // Every turn strictly counter-clockwise, and the boundary winding once: each left
    // turn is less than half a revolution, so the edge direction crosses the x axis (the
    // sign of its y component changes, zeros skipped) exactly twice per revolution, and a
    // pentagram, which turns left at every vertex but winds twice, crosses it four times.
    let n = ring.len();
    let mut crossings = 0;
    let mut heading = 0.0f64;
    for i in 0..n {
        let (prev, here, next) = (ring[(i + n - 1) % n].1, ring[i].1, ring[(i + 1) % n].1);
        let (e1, e2) = (here - prev, next - here);
        if e1.cross(e2) <= 0.0 {
            return Err(not_convex(ring[i]));
        }
        if e2.y != 0.0 {
            if heading != 0.0 && (e2.y > 0.0) != (heading > 0.0) {
                crossings += 1;
            }
            heading = e2.y;
        }
        if crossings > 2 {
            return Err(not_convex(ring[(i + 1) % n]));
        }
    }
    if n > MAX_VERTICES {
        return Err(PolygonError::TooManyVertices {
            count: n,
            max: MAX_VERTICES,
        });
    }
    Ok(ring.into_iter().map(|(_, v)| v).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(points: &[(f64, f64)]) -> Result<ConvexPolygon, PolygonError> {
        ConvexPolygon::new(points.iter().map(|&(x, y)| Vec2::new(x, y)).collect())
    }

    #[test]
    fn a_reflex_vertex_is_named() {
        // The fourth vertex (index 3) points inward.
        let err = poly(&[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (1.0, 1.0), (0.0, 2.0)]).unwrap_err();
        assert_eq!(
            err,
            PolygonError::NotConvex {
                index: 3,
                x: 1.0,
                y: 1.0
            }
        );
    }

    #[test]
    fn a_spike_that_doubles_back_is_not_a_collinear_point() {
        let err = poly(&[(0.0, 0.0), (2.0, 0.0), (3.0, 0.0), (1.0, 0.0), (1.0, 1.0)]);
        assert!(
            matches!(err, Err(PolygonError::NotConvex { .. })),
            "{err:?}"
        );
    }

    #[test]
    fn a_pentagram_winds_twice_and_is_refused() {
        let star: Vec<(f64, f64)> = (0..5)
            .map(|k| {
                let a = std::f64::consts::TAU * f64::from(2 * k) / 5.0;
                (a.cos(), a.sin())
            })
            .collect();
        assert!(matches!(poly(&star), Err(PolygonError::NotConvex { .. })));
    }

    #[test]
    fn degenerate_lists_are_refused_with_the_count_that_remains() {
        assert_eq!(
            poly(&[(0.0, 0.0), (1.0, 0.0)]),
            Err(PolygonError::TooFewVertices { count: 2 })
        );
        // All on one line: the first vertex visited doubles back.
        assert!(matches!(
            poly(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (0.5, 0.0)]),
            Err(PolygonError::NotConvex { .. })
        ));
        assert_eq!(
            poly(&[(1.0, 1.0), (1.0, 1.0), (1.0, 1.0)]),
            Err(PolygonError::TooFewVertices { count: 1 })
        );
        assert!(matches!(
            poly(&[(0.0, 0.0), (f64::NAN, 0.0), (0.0, 1.0)]),
            Err(PolygonError::NonFinite { index: 1, .. })
        ));
    }

    #[test]
    fn too_many_vertices_are_refused() {
        let n = MAX_VERTICES + 1;
        let ring: Vec<(f64, f64)> = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                (a.cos(), a.sin())
            })
            .collect();
        assert_eq!(
            poly(&ring),
            Err(PolygonError::TooManyVertices {
                count: n,
                max: MAX_VERTICES
            })
        );
    }

    #[test]
    fn a_triangle_has_the_textbook_moment() {
        // Right triangle with legs a, b: J_c = A (a² + b²) / 18, A = ab/2.
        let (a, b) = (3.0, 2.0);
        let t = poly(&[(0.0, 0.0), (a, 0.0), (0.0, b)]).unwrap();
        let area = a * b / 2.0;
        assert!((t.polar_moment() - area * (a * a + b * b) / 18.0).abs() < 1e-14);
        assert_eq!(t.centroid(), Vec2::new(1.0, 2.0 / 3.0));
        assert!((t.perimeter() - (a + b + a.hypot(b))).abs() < 1e-14);
    }

    #[test]
    fn clearance_is_the_distance_to_the_nearest_other_edge_line() {
        // A 2 × 1 rectangle: each corner is 1 from the far long side and 2 from the far
        // short side. A regular hexagon of side 1: √3/2 to the lines of the edges next
        // but one.
        let r = poly(&[(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (0.0, 1.0)]).unwrap();
        assert!((0..4).all(|i| r.clearance(i) == 1.0));
        let hexagon: Vec<(f64, f64)> = (0..6)
            .map(|k| {
                let a = std::f64::consts::FRAC_PI_3 * f64::from(k);
                (a.cos(), a.sin())
            })
            .collect();
        let h = poly(&hexagon).unwrap();
        assert!((0..6).all(|i| (h.clearance(i) - 3f64.sqrt() / 2.0).abs() < 1e-15));
        assert_eq!(r.shortest_edge(), 1.0);
        assert!((h.shortest_edge() - 1.0).abs() < 1e-15);
        // Scaling scales it; moving keeps it.
        let half = r.scaled(0.5).unwrap();
        assert!((0..4).all(|i| half.clearance(i) == 0.5));
        let moved = r.rotated(0.3, Vec2::new(5.0, -1.0));
        assert!((0..4).all(|i| moved.clearance(i) == 1.0));
        assert_eq!((half.shortest_edge(), moved.shortest_edge()), (0.5, 1.0));
        // The rounding they carry grows with each motion, by ulps of the coordinates.
        assert!(r.drift() < moved.drift() && moved.drift() < 1e-13);
    }

    #[test]
    fn scaling_refuses_a_non_positive_factor() {
        let t = poly(&[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]).unwrap();
        assert_eq!(t.scaled(0.0), Err(PolygonError::BadScale { factor: 0.0 }));
        let half = t.scaled(0.5).unwrap();
        assert!((half.area() - t.area() / 4.0).abs() < 1e-16);
        assert!((half.centroid() - t.centroid()).length() < 1e-16);
    }
}
