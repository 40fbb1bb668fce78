//! VTK PolyData frames for ParaView: the grains as polygons, with each grain's velocity
//! and the contact force on it as cell data, one `frames/frame-NNNNNNNNNN.vtp` per frame
//! and a `frames.pvd` collection indexing them by time.

use std::fmt::Write as _;
use std::path::Path;

use dem_core::{BodyKind, State};

use crate::output::write_atomically;

/// The XML of one frame: the grains of `state` (x wrapped into the period).
#[must_use]
pub fn vtp(state: &State) -> String {
    let polygons: Vec<_> = state
        .polygons()
        .filter(|(_, kind)| *kind == BodyKind::Grain)
        .map(|(p, _)| p)
        .collect();
    let n_points: usize = polygons.iter().map(|p| p.vertex_count()).sum();
    let mut points = String::new();
    let (mut connectivity, mut offsets) = (String::new(), String::new());
    let mut next = 0usize;
    for polygon in &polygons {
        for v in polygon.vertices() {
            let _ = write!(points, "{} {} 0 ", v.x, v.y);
            let _ = write!(connectivity, "{next} ");
            next += 1;
        }
        let _ = write!(offsets, "{next} ");
    }
    let (mut velocity, mut force) = (String::new(), String::new());
    for (i, grain) in state.grains().iter().enumerate() {
        let f = state.contact_force(i);
        let _ = write!(velocity, "{} {} 0 ", grain.velocity.x, grain.velocity.y);
        let _ = write!(force, "{} {} 0 ", f.x, f.y);
    }
    format!(
        "<?xml version=\"1.0\"?>\n\
         <VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n\
         <PolyData>\n\
         <Piece NumberOfPoints=\"{n_points}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n\
         <Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">{points}</DataArray></Points>\n\
         <Polys>\n\
         <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">{connectivity}</DataArray>\n\
         <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">{offsets}</DataArray>\n\
         </Polys>\n\
         <CellData Vectors=\"velocity\">\n\
         <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">{velocity}</DataArray>\n\
         <DataArray type=\"Float64\" Name=\"contact_force\" NumberOfComponents=\"3\" format=\"ascii\">{force}</DataArray>\n\
         </CellData>\n\
         </Piece>\n\
         </PolyData>\n\
         </VTKFile>\n",
        polygons.len()
    )
}

/// The frames written so far, for the `.pvd` index.
#[derive(Clone, Debug, Default)]
pub struct Frames {
    entries: Vec<(f64, String)>,
}

impl Frames {
    /// The frames of `dir/frames.pvd` up to time `t_s`, to go on from a checkpoint taken
    /// then (none if there is no index).
    #[must_use]
    pub fn resume(dir: &Path, t_s: f64) -> Self {
        let text = std::fs::read_to_string(dir.join("frames.pvd")).unwrap_or_default();
        let entries = text
            .lines()
            .filter_map(|line| {
                let t: f64 = line
                    .split("timestep=\"")
                    .nth(1)?
                    .split('"')
                    .next()?
                    .parse()
                    .ok()?;
                let file = line.split("file=\"").nth(1)?.split('"').next()?.to_owned();
                (t <= t_s).then_some((t, file))
            })
            .collect();
        Self { entries }
    }

    /// Writes the frame of `state` into `dir/frames/` and rewrites `dir/frames.pvd`.
    ///
    /// # Errors
    ///
    /// The file system's error.
    pub fn write(&mut self, dir: &Path, state: &State) -> std::io::Result<()> {
        std::fs::create_dir_all(dir.join("frames"))?;
        let name = format!("frames/frame-{:010}.vtp", state.steps());
        write_atomically(&dir.join(&name), vtp(state).as_bytes())?;
        self.entries.push((state.time_s(), name));
        let mut pvd = String::from(
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n",
        );
        for (t, file) in &self.entries {
            let _ = writeln!(
                pvd,
                "<DataSet timestep=\"{t}\" part=\"0\" file=\"{file}\"/>"
            );
        }
        pvd.push_str("</Collection>\n</VTKFile>\n");
        write_atomically(&dir.join("frames.pvd"), pvd.as_bytes())
    }
}
