//! The broad phase: a periodic cell list builds the candidate pairs (shapes closer than
//! their bounding radii plus the Verlet skin), rebuilt only when some body has moved by
//! more than half the skin; contact histories carry over under their pair's identity.

use polyclip::Vec2;

use crate::contact::Pair;
use crate::state::{BodyKind, State};
use crate::{DemError, Params};

/// The side of a broad-phase cell: no two shapes farther apart than this can become a
/// candidate pair.
fn cell_size(state: &State, params: &Params) -> f64 {
    2.0 * state.max_bound_m + params.skin_m
}

/// Refuses a period shorter than three broad-phase cells: with at least three cells
/// across, a shape meets each other shape through at most one periodic image.
pub(crate) fn check_period(state: &State, params: &Params) -> Result<(), DemError> {
    let cell = cell_size(state, params);
    if state.period_m < 3.0 * cell {
        return Err(DemError::Param {
            field: "period_m",
            value: state.period_m,
            allowed: "at least three times (2 × the largest shape's bounding radius + skin)",
        });
    }
    Ok(())
}

/// Whether some body has moved (its displacement plus its bounding radius times its turn)
/// by more than half the skin since the last rebuild.
pub(crate) fn needs_rebuild(state: &State, params: &Params) -> bool {
    if state.rebuilt_at.len() != state.bodies.len() {
        return true;
    }
    let half_skin = 0.5 * params.skin_m;
    let bound = state.max_bound_m;
    state
        .bodies
        .iter()
        .zip(&state.rebuilt_at)
        .any(|(body, &(at, angle))| {
            let moved = (body.unwrapped_position(state.period_m) - at).length();
            moved + bound * (body.angle - angle).abs() > half_skin
        })
}

/// Rebuilds the candidate pairs from the current world polygons, keeping the history of
/// every pair that stays a candidate.
pub(crate) fn rebuild(state: &mut State, params: &Params) {
    let period = state.period_m;
    let cell = cell_size(state, params);
    let nx = ((period / cell).floor() as usize).max(3);
    let cell_w = period / nx as f64;
    // Each shape's centre in world coordinates, x wrapped.
    let centres: Vec<Vec2> = state
        .shapes
        .iter()
        .zip(&state.world)
        .map(|(shape, world)| {
            let body = &state.bodies[shape.body as usize];

            let c = match body.kind {
                BodyKind::Grain => body.position,
                _ => world.centroid(),
            };
            Vec2::new(c.x.rem_euclid(period), c.y)
        })
        .collect();
    let y_min = centres.iter().map(|c| c.y).fold(f64::INFINITY, f64::min);
    let y_max = centres
        .iter()
        .map(|c| c.y)
        .fold(f64::NEG_INFINITY, f64::max);
    // Rows at least a cell high, and no more rows than four per shape: a grain thrown far
    // off would otherwise ask for a grid as tall as its flight. Taller rows only add
    // candidates, never lose one.
    let span = (y_max - y_min).max(0.0);
    let cell_h = cell.max(span / (4 * centres.len() + 1) as f64);
    let ny = ((span / cell_h).floor() as usize).min(4 * centres.len()) + 1;
    let cell_of = |c: Vec2| -> (usize, usize) {
        let ix = ((c.x / cell_w) as usize).min(nx - 1);
        let iy = (((c.y - y_min) / cell_h) as usize).min(ny - 1);
        (ix, iy)
    };
    // Counting sort of the shapes into cells (row-major), so that the build is O(N).
    let mut start = vec![0usize; nx * ny + 1];
    for &c in &centres {
        let (ix, iy) = cell_of(c);
        start[iy * nx + ix + 1] += 1;
    }
    for k in 0..nx * ny {
        start[k + 1] += start[k];
    }
    let mut fill = start.clone();
    let mut members = vec![0u32; centres.len()];
    for (s, &c) in centres.iter().enumerate() {
        let (ix, iy) = cell_of(c);
        members[fill[iy * nx + ix]] = s as u32;
        fill[iy * nx + ix] += 1;
    }

    let mut pairs = Vec::with_capacity(state.pairs.len().max(4 * centres.len()));
    for (s, &cs) in centres.iter().enumerate() {
        let shape = &state.shapes[s];
        let owner = shape.body;
        let kind = state.bodies[owner as usize].kind;
        let (ix, iy) = cell_of(cs);
        for dy in [-1i64, 0, 1] {
            let jy = iy as i64 + dy;
            if jy < 0 || jy >= ny as i64 {
                continue;
            }
            for dx in [nx - 1, 0, 1] {
                let jx = (ix + dx) % nx;
                let k = jy as usize * nx + jx;
                for &t in &members[start[k]..start[k + 1]] {
                    let t_shape = &state.shapes[t as usize];
                    if t as usize <= s || t_shape.body == owner {
                        continue;
                    }
                    // Two fixed polygons never interact.
                    let t_kind = state.bodies[t_shape.body as usize].kind;
                    if kind == BodyKind::LowerBlock && t_kind == BodyKind::LowerBlock {
                        continue;
                    }
                    let ct = centres[t as usize];
                    let dxw = ct.x - cs.x;
                    let wrap = -(dxw / period).round();
                    let gap = Vec2::new(dxw + wrap * period, ct.y - cs.y);
                    let reach = shape.bound_m + t_shape.bound_m + params.skin_m;
                    if gap.length_squared() >= reach * reach {
                        continue;
                    }
                    // `wrap` periods move t's wrapped centre next to s's. The pair's
                    // image is relative to the unwrapped positions: the evaluation
                    // moves t's world polygon by (image + n_t − n_s)·L.
                    let image = wrap as i64
                        - world_wrap_shift(state, s, t as usize, period)
                        - state.bodies[t_shape.body as usize].image
                        + state.bodies[owner as usize].image;
                    pairs.push(Pair::new(s as u32, t, image));
                }
            }
        }
    }
    pairs.sort_unstable_by_key(Pair::key);

    // Carry the history of pairs that stay candidates (both lists are sorted).
    let old = std::mem::take(&mut state.pairs);
    let mut old_iter = old.iter().peekable();
    for pair in &mut pairs {
        while old_iter.next_if(|o| o.key() < pair.key()).is_some() {}
        if let Some(o) = old_iter.next_if(|o| o.key() == pair.key()) {
            // The same pair: its whole record, history included, carries over.
            *pair = o.clone();
        }
    }
    state.pairs = pairs;
    state.adjacency.clear();
    state.pair_bodies.clear();
    state.rebuilt_at = state
        .bodies
        .iter()
        .map(|b| (b.unwrapped_position(period), b.angle))
        .collect();
}

/// The periods between where shape `t`'s world polygon sits relative to its wrapped
/// centre, less the same for `s`: face polygons keep their world x (which may lie past
/// 0 or L) while the cell list uses centres wrapped into the period.
fn world_wrap_shift(state: &State, s: usize, t: usize, period: f64) -> i64 {
    let offset = |i: usize| -> i64 {
        let shape = &state.shapes[i];
        let body = &state.bodies[shape.body as usize];
        let c = match body.kind {
            BodyKind::Grain => body.position.x,
            _ => state.world[i].centroid().x,
        };
        // The centre was wrapped by this many periods.
        (c / period).floor() as i64
    };
    offset(t) - offset(s)
}
