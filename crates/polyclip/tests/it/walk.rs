//! The hinted overlap (`overlap_hinted`) against its reference, `overlap_shifted`, on
//! random pairs (including slivers, nearly contained pairs and large shifts) and on a
//! sample of pairs recorded from a simulation; its result's independence of the hint, and
//! the coherent contact's of its certificates, bit for bit.

use polyclip::{
    Coherence, Contact, ConvexPolygon, CrossingHint, Overlap, Vec2, contact_coherent,
    contact_hinted, overlap_hinted, overlap_shifted,
};
use proptest::prelude::*;

use crate::properties::{grain, pair, sliver};

/// The bits of every field of a result.
fn bits(o: Option<Overlap>) -> Option<[u64; 8]> {
    o.map(|o| {
        [
            o.area,
            o.centroid.x,
            o.centroid.y,
            o.normal.x,
            o.normal.y,
            o.chord_length,
            o.chord_midpoint.x,
            o.chord_midpoint.y,
        ]
        .map(f64::to_bits)
    })
}

/// `overlap_hinted` with a default hint agrees with `overlap_shifted`: the same `Some` or
/// `None` and the same kind of chord, and every quantity within what rounding can make of
/// it. Both compute the same ring, with vertices that differ by the rounding of the
/// crossing points: a few units of 2⁻⁵³ times the coordinates' magnitude across the edges,
/// `1/sin θ` times that along them where the edges cross at an angle θ; `vertex` is a
/// hundred times the former, and `1 + chord²/A` bounds `1/sin θ` up to a factor of order
/// one (a sliver of length L and thickness h has `sin θ ≈ h/L ≈ A/L²`). Moving a ring's
/// boundary by `vertex` across it changes its area by at most `vertex` times its perimeter
/// (below 4D for polygons of size D) and its centroid by at most 2·vertex·perimeter·D/A;
/// the chord's ends move by `vertex·(1 + chord²/A)`, and the normal by that over the
/// chord's length. On top of that, 1e-10 of each quantity's scale covers the different
/// order of the operations.
fn agrees(a: &ConvexPolygon, b: &ConvexPolygon, shift: Vec2) -> Result<(), TestCaseError> {
    let reference = overlap_shifted(a, b, shift);
    let ours = overlap_hinted(a, b, shift, &mut CrossingHint::default());
    let (r, o) = match (reference, ours) {
        (None, None) => return Ok(()),
        (Some(r), Some(o)) => (r, o),
        _ => return Err(TestCaseError::fail(format!("{reference:?} vs {ours:?}"))),
    };
    prop_assert_eq!(
        std::mem::discriminant(&r.chord),
        std::mem::discriminant(&o.chord)
    );
    let size = a.perimeter().max(b.perimeter());
    let magnitude = [a.vertices()[0], b.vertices()[0] + shift]
        .iter()
        .map(|v| v.x.abs().max(v.y.abs()))
        .fold(0.0, f64::max);
    let vertex = 1e-14 * (magnitude + size);
    prop_assert!(
        (r.area - o.area).abs() <= 1e-10 * r.area + 4.0 * vertex * size,
        "area {:e} vs {:e}",
        r.area,
        o.area
    );
    let centroid = 1e-10 * size + 8.0 * vertex * size * size / r.area;
    prop_assert!(
        (r.centroid - o.centroid).length() <= centroid,
        "{r:?} vs {o:?}"
    );
    let end = 4.0 * vertex * (1.0 + r.chord_length * r.chord_length / r.area);
    prop_assert!(
        (r.chord_length - o.chord_length).abs() <= 1e-10 * r.chord_length + end,
        "{r:?} vs {o:?}"
    );
    if r.chord_length > 0.0 {
        prop_assert!(
            (r.normal - o.normal).length() <= 1e-10 + end / r.chord_length,
            "{r:?} vs {o:?}"
        );
    }
    prop_assert!(
        (r.chord_midpoint - o.chord_midpoint).length() <= 1e-10 * size + end,
        "{r:?} vs {o:?}"
    );
    Ok(())
}

/// The result is the same, bit for bit, with no hint, with the hint that call leaves
/// (the right one), with `stale` (a hint for other polygons, or for these elsewhere) and
/// with the hint a stale call leaves; and every call leaves the same hint.
fn hint_free(
    a: &ConvexPolygon,
    b: &ConvexPolygon,
    shift: Vec2,
    stale: CrossingHint,
) -> Result<(), TestCaseError> {
    let mut right = CrossingHint::default();
    let cold = bits(overlap_hinted(a, b, shift, &mut right));
    let mut again = right;
    prop_assert_eq!(cold, bits(overlap_hinted(a, b, shift, &mut again)));
    let mut wrong = stale;
    prop_assert_eq!(cold, bits(overlap_hinted(a, b, shift, &mut wrong)));
    prop_assert_eq!((again, wrong), (right, right));
    Ok(())
}

/// The hint `overlap_hinted` leaves for `b` moved by `by` and turned by `angle`: what a
/// contact's hint from the step before looks like when its grains have moved.
fn hint_after(
    a: &ConvexPolygon,
    b: &ConvexPolygon,
    shift: Vec2,
    by: Vec2,
    angle: f64,
) -> CrossingHint {
    let mut hint = CrossingHint::default();
    let moved = b.rotated(angle, b.centroid()).translated(by);
    let _ = overlap_hinted(a, &moved, shift, &mut hint);
    hint
}

/// The bits of every field of a contact.
fn contact_bits(c: Option<Contact>) -> Option<[u64; 6]> {
    c.map(|c| {
        [
            c.area,
            c.normal.x,
            c.normal.y,
            c.chord_length,
            c.chord_midpoint.x,
            c.chord_midpoint.y,
        ]
        .map(f64::to_bits)
    })
}

/// `p` at pose `k` of a path: turned by `k·turn` about its centroid, then moved by `k·by`.
fn posed(p: &ConvexPolygon, k: f64, by: Vec2, turn: f64) -> ConvexPolygon {
    p.rotated(k * turn, p.centroid()).translated(by * k)
}

/// A bound on how far the exact polygon moved from `from` to `to`: the furthest a vertex
/// moved, with far more than the rounding of both to spare.
fn moved(from: &ConvexPolygon, to: &ConvexPolygon) -> f64 {
    let furthest = from
        .vertices()
        .iter()
        .zip(to.vertices())
        .map(|(&p, &q)| (q - p).length())
        .fold(0.0, f64::max);
    furthest * (1.0 + 1e-9) + 1e-12 * from.perimeter()
}

/// Along a path of `calls` small rigid motions of both polygons, each by `step` of their
/// size a call (turning by as much at their radius), `contact_coherent` with an odometer
/// that adds up each call's motion gives `contact_hinted`'s bits, whether its
/// certificates hold (tiny steps) or run out (larger ones).
fn coherent_along(
    a: &ConvexPolygon,
    b: &ConvexPolygon,
    direction: Vec2,
    turn: f64,
    step: f64,
    calls: usize,
) -> Result<(), TestCaseError> {
    let size = a.perimeter().max(b.perimeter());
    let (by, turn) = (direction * (step * size), turn * step);
    let mut coherence = Coherence::default();
    let mut odometer = 0.0;
    let (mut then_a, mut then_b) = (a.clone(), b.clone());
    for k in 0..calls {
        let k = k as f64;
        // The first moves the other way, turning half as fast the other way.
        let (now_a, now_b) = (posed(a, k, -by * 0.5, -0.5 * turn), posed(b, k, by, turn));
        odometer += moved(&then_a, &now_a) + moved(&then_b, &now_b);
        let coherent = contact_coherent(&now_a, &now_b, Vec2::ZERO, odometer, &mut coherence);
        let hinted = contact_hinted(&now_a, &now_b, Vec2::ZERO, &mut CrossingHint::default());
        prop_assert_eq!(contact_bits(coherent), contact_bits(hinted), "call {}", k);
        (then_a, then_b) = (now_a, now_b);
    }
    Ok(())
}

/// A grain nearly inside another: the second shrunk to 0.3–0.999 of the first's size
/// about a point near the first's centroid, so that it pokes out a little or not at all.
fn nested() -> impl Strategy<Value = (ConvexPolygon, ConvexPolygon)> {
    (
        grain(),
        0.3f64..0.999,
        -0.3f64..0.3,
        -0.3f64..0.3,
        0.0f64..0.2,
    )
        .prop_map(|(a, factor, x, y, turn)| {
            let r = a.equivalent_radius();
            let b = a
                .rotated(turn, a.centroid())
                .scaled(factor)
                .expect("a positive factor")
                .translated(Vec2::new(x, y) * r);
            (a, b)
        })
}

/// A grain whose edge nearly parallels one of the other's: the second is the first turned
/// by a tiny angle about a vertex and pushed in along that edge's inward normal.
fn parallel() -> impl Strategy<Value = (ConvexPolygon, ConvexPolygon)> {
    (grain(), -12.0f64..-3.0, -12.0f64..-3.0, 0usize..12).prop_map(|(a, turn, depth, k)| {
        let v = a.vertices();
        let i = k % v.len();
        let edge = v[(i + 1) % v.len()] - v[i];
        let size = a.perimeter();
        // The image across the edge, turned by 10^turn and pushed 10^depth of the size back
        // in: its edge lies along the first's, nearly parallel.
        let mirrored: Vec<Vec2> = v
            .iter()
            .map(|&p| {
                let d = p - v[i];
                let along = edge * (d.dot(edge) / edge.length_squared());
                v[i] + along - (d - along)
            })
            .collect();
        let b = ConvexPolygon::new(mirrored).expect("a mirror image is convex");
        let inward = edge.perp() / edge.length();
        let b = b
            .rotated(10f64.powf(turn), v[i] + edge * 0.5)
            .translated(inward * 10f64.powf(depth) * size);
        (a, b)
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn random_pairs_agree_with_overlap_shifted((a, b) in pair()) {
        agrees(&a, &b, Vec2::ZERO)?;
    }

    #[test]
    fn slivers_agree_with_overlap_shifted((a, b) in sliver()) {
        agrees(&a, &b, Vec2::ZERO)?;
    }

    #[test]
    fn nested_pairs_agree_with_overlap_shifted((a, b) in nested()) {
        agrees(&a, &b, Vec2::ZERO)?;
    }

    #[test]
    fn nearly_parallel_edges_agree_with_overlap_shifted((a, b) in parallel()) {
        agrees(&a, &b, Vec2::ZERO)?;
    }

    /// A periodic image: the second polygon stored a period `L` away and shifted back.
    #[test]
    fn large_shifts_agree_with_overlap_shifted((a, b) in pair(), period in prop_oneof![1e-2f64..1e-1, 1.0f64..1e3]) {
        let shift = Vec2::new(period, 0.0);
        agrees(&a, &b.translated(-shift), shift)?;
    }

    #[test]
    fn the_result_does_not_depend_on_the_hint(
        (a, b) in prop_oneof![pair(), sliver(), nested(), parallel()],
        (x, y, angle) in (-1e-4f64..1e-4, -1e-4f64..1e-4, -0.2f64..0.2),
    ) {
        // Stale hints: this contact a step before (moved by up to a tenth of a grain) and
        // the swapped pair's; a wrong one: another pair's, the second turned half round.
        let stale = hint_after(&a, &b, Vec2::ZERO, Vec2::new(x, y), angle);
        hint_free(&a, &b, Vec2::ZERO, stale)?;
        hint_free(&a, &b, Vec2::ZERO, hint_after(&b, &a, Vec2::ZERO, Vec2::ZERO, 0.0))?;
        hint_free(&a, &b, Vec2::ZERO, hint_after(&a, &b, Vec2::ZERO, Vec2::ZERO, 3.0))?;
    }

    #[test]
    fn the_coherent_contact_does_not_depend_on_its_certificates(
        (a, b) in prop_oneof![pair(), sliver(), nested(), parallel()],
        (angle, turn, step) in (0.0f64..std::f64::consts::TAU, -1.0f64..1.0, -13.0f64..-3.0),
    ) {
        let (sin, cos) = angle.sin_cos();
        coherent_along(&a, &b, Vec2::new(cos, sin), turn, 10f64.powf(step), 40)?;
    }
}

/// The fixture's pairs: every 1000th of 400 000 candidate pairs recorded from a sheared
/// Voronoi packing, one a line, as the bits of the first's vertex coordinates, the
/// second's and the shift (`|`-separated hexadecimal `f64` bits).
fn recorded_pairs() -> Vec<(ConvexPolygon, ConvexPolygon, Vec2)> {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/polyclip/recorded_pairs.txt");
    let text = std::fs::read_to_string(&path).expect("the fixture is readable");
    let numbers = |field: &str| -> Vec<f64> {
        field
            .split_whitespace()
            .map(|h| f64::from_bits(u64::from_str_radix(h, 16).expect("hexadecimal bits")))
            .collect()
    };
    let polygon = |field: &str| {
        let xy = numbers(field);
        ConvexPolygon::new(xy.chunks(2).map(|c| Vec2::new(c[0], c[1])).collect())
            .expect("a recorded grain is valid")
    };
    text.lines()
        .map(|line| {
            let fields: Vec<&str> = line.split('|').collect();
            let shift = numbers(fields[2]);
            (
                polygon(fields[0]),
                polygon(fields[1]),
                Vec2::new(shift[0], shift[1]),
            )
        })
        .collect()
}

#[test]
fn recorded_pairs_agree_and_do_not_depend_on_the_hint() {
    let pairs = recorded_pairs();
    assert_eq!(pairs.len(), 400);
    let mut plain = 0;
    // Each pair's stale hint is the one the pair before left.
    let mut stale = CrossingHint::default();
    for (a, b, shift) in &pairs {
        agrees(a, b, *shift).expect("agrees with overlap_shifted");
        hint_free(a, b, *shift, stale).expect("the same bits with any hint");
        let mut hint = CrossingHint::default();
        let _ = overlap_hinted(a, b, *shift, &mut hint);
        plain += usize::from(hint != CrossingHint::default());
        stale = hint;
    }
    // Nearly every recorded contact is the plain case (the fast path is tested, not only
    // the fallback).
    assert!(plain >= 390, "{plain} plain of 400");
}
