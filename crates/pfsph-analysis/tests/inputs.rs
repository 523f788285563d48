//! Inputs: PNG images (binary, labelled, RGB with tolerance) and particle data, with
//! their typed errors.

use std::path::PathBuf;

use pfsph_analysis::raster::{
    Colour, EmptyCellRule, ImageOptions, Kind, ParticleData, Phase, RasterOptions, decode_png,
    grid_to_png, rasterise_particles, read_png, write_png,
};
use pfsph_analysis::{AnalysisError, Cell, FlowDirection, LabelledGrid};

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("pfsph-analysis-{}-{name}", std::process::id()))
}

fn encode(img: image::RgbImage) -> Vec<u8> {
    let mut buf = std::io::Cursor::new(Vec::new());
    img.write_to(&mut buf, image::ImageFormat::Png).unwrap();
    buf.into_inner()
}

#[test]
fn written_grids_read_back_unchanged() {
    let mut g = LabelledGrid::new(
        7,
        5,
        Cell::Defending,
        [1e-3, 2e-3],
        5e-6,
        FlowDirection::MinusY,
    )
    .unwrap();
    g.set(0, 0, Cell::Solid);
    g.set(6, 4, Cell::Invading);
    g.set(3, 2, Cell::Invading);
    let path = tmp("roundtrip.png");
    write_png(&g, &path).unwrap();
    let opts = ImageOptions {
        flow: FlowDirection::MinusY,
        pixel_size: 5e-6,
        origin: [1e-3, 2e-3],
        ..Default::default()
    };
    let back = read_png(&path, &opts).unwrap();
    std::fs::remove_file(&path).ok();
    assert_eq!(back, g);
    // In memory too.
    assert_eq!(decode_png(&grid_to_png(&g).unwrap(), &opts).unwrap(), g);
}

#[test]
fn image_rows_are_flipped_so_y_points_up() {
    // 2 × 2 image: top-left pixel white (invading), the rest black.
    let mut img = image::RgbImage::new(2, 2);
    img.put_pixel(0, 0, image::Rgb([255, 255, 255]));
    let opts = ImageOptions {
        invading: Colour([255, 255, 255]),
        solid: None,
        ..Default::default()
    };
    let g = decode_png(&encode(img), &opts).unwrap();
    assert_eq!(g.get(0, 1), Some(Cell::Invading));
    assert_eq!(g.get(0, 0), Some(Cell::Defending));
    assert_eq!(g.count(Cell::Solid), 0);
}

#[test]
fn labelled_and_antialiased_images() {
    // Grey levels 0 / 1 / 2 as a labelled image.
    let img = image::RgbImage::from_fn(3, 1, |x, _| image::Rgb([x as u8; 3]));
    let opts = ImageOptions {
        solid: Some(Colour([0, 0, 0])),
        invading: Colour([2, 2, 2]),
        tolerance: 0,
        ..Default::default()
    };
    let g = decode_png(&encode(img), &opts).unwrap();
    assert_eq!(g.cells(), &[Cell::Solid, Cell::Defending, Cell::Invading]);
    // A photograph: colours near the nominal ones match within the tolerance.
    let img = image::RgbImage::from_fn(4, 1, |x, _| {
        image::Rgb(match x {
            0 => [10, 5, 0],      // near black: solid
            1 => [200, 30, 40],   // near red: invading
            2 => [240, 240, 235], // background: defending
            _ => [150, 40, 40],   // too far from red: defending
        })
    });
    let opts = ImageOptions {
        invading: "red".parse().unwrap(),
        solid: Some("#000000".parse().unwrap()),
        tolerance: 60,
        ..Default::default()
    };
    let g = decode_png(&encode(img), &opts).unwrap();
    assert_eq!(
        g.cells(),
        &[
            Cell::Solid,
            Cell::Invading,
            Cell::Defending,
            Cell::Defending
        ]
    );
}

#[test]
fn image_errors_are_typed() {
    let missing = tmp("does-not-exist.png");
    match read_png(&missing, &ImageOptions::default()) {
        Err(AnalysisError::ImageNotFound { path }) => assert_eq!(path, missing),
        other => panic!("expected ImageNotFound, got {other:?}"),
    }
    let junk = tmp("junk.png");
    std::fs::write(&junk, b"not a png at all").unwrap();
    let r = read_png(&junk, &ImageOptions::default());
    std::fs::remove_file(&junk).ok();
    assert!(matches!(r, Err(AnalysisError::ImageDecode { .. })), "{r:?}");
    // A directory cannot be read as a file.
    let r = read_png(std::env::temp_dir(), &ImageOptions::default());
    assert!(matches!(r, Err(AnalysisError::ImageRead { .. })), "{r:?}");
    // Bad options, before any file access.
    let bad = ImageOptions {
        pixel_size: 0.0,
        ..Default::default()
    };
    assert!(matches!(
        read_png(&missing, &bad),
        Err(AnalysisError::InvalidOption {
            option: "pixel_size",
            ..
        })
    ));
    let same = ImageOptions {
        invading: Colour([0, 0, 0]),
        solid: Some(Colour([10, 10, 10])),
        tolerance: 5,
        ..Default::default()
    };
    assert!(matches!(
        decode_png(&[], &same),
        Err(AnalysisError::InvalidOption {
            option: "invading",
            ..
        })
    ));
    assert!(matches!(
        decode_png(&[0x89, b'P', b'N', b'G'], &ImageOptions::default()),
        Err(AnalysisError::ImageDecode { .. })
    ));
    // Error messages name the problem.
    let msg = read_png(&missing, &ImageOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("not found") && msg.contains("does-not-exist"),
        "{msg}"
    );
    assert!(
        "+z".parse::<FlowDirection>()
            .unwrap_err()
            .to_string()
            .contains("+x, -x, +y or -y")
    );
}

/// A square lattice of particles at spacing `dx`: a solid grain (disc) in a defending
/// fluid, with an invading slab on the left.
fn particle_lattice(nx: usize, ny: usize, dx: f64) -> (Vec<[f64; 2]>, Vec<Phase>, Vec<Kind>) {
    let (mut p, mut ph, mut k) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..ny {
        for i in 0..nx {
            let (x, y) = (i as f64 * dx + 3e-4, j as f64 * dx - 1e-4);
            // Grain of radius 6 dx centred on particle (20, 10), in lattice units.
            let r2 = (i as i64 - 20).pow(2) + (j as i64 - 10).pow(2);
            // Solid particles only within 3 dx of the grain surface (SPH style).
            if r2 < 36 {
                if r2 >= 9 {
                    p.push([x, y]);
                    ph.push(Phase::Defending);
                    k.push(Kind::Solid);
                }
                continue;
            }
            p.push([x, y]);
            ph.push(if i < 8 {
                Phase::Invading
            } else {
                Phase::Defending
            });
            k.push(Kind::Fluid);
        }
    }
    (p, ph, k)
}

#[test]
fn particles_rasterise_one_cell_per_particle() {
    let dx = 2e-6;
    let (p, ph, k) = particle_lattice(40, 21, dx);
    let data = ParticleData::new(&p, &ph, &k).unwrap();
    let g = rasterise_particles(&data, &RasterOptions::default()).unwrap();
    assert_eq!((g.nx(), g.ny()), (40, 21));
    assert!((g.cell_size() - dx).abs() < 1e-15);
    assert_eq!(g.count(Cell::Invading), 8 * 21);
    // The empty grain interior (radius 3 dx) is filled from the solid shell.
    for (i, j) in [(20, 10), (19, 10), (21, 11)] {
        assert_eq!(g.get(i, j), Some(Cell::Solid), "({i},{j})");
    }
    let grain_cells = g.count(Cell::Solid);
    let disc = (0..40 * 21)
        .filter(|&q| ((q % 40) as f64 - 20.0).powi(2) + ((q / 40) as f64 - 10.0).powi(2) < 36.0)
        .count();
    assert_eq!(grain_cells, disc);
    // With the "solid" rule the interior is solid as well; with a zero fill distance too.
    let g2 = rasterise_particles(
        &data,
        &RasterOptions {
            empty: EmptyCellRule::Solid,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(g2, g);
}

#[test]
fn holes_in_the_fluid_are_filled_from_the_nearest_cell() {
    let dx = 1.0;
    let (mut p, mut ph, mut k) = particle_lattice(40, 21, dx);
    // Remove one invading and one defending particle.
    for target in [[3.0003, 5.0 - 0.0001], [30.0003, 5.0 - 0.0001]] {
        let q = p
            .iter()
            .position(|x| (x[0] - target[0]).abs() < 1e-3 && (x[1] - target[1]).abs() < 1e-3)
            .unwrap();
        p.remove(q);
        ph.remove(q);
        k.remove(q);
    }
    let data = ParticleData::new(&p, &ph, &k).unwrap();
    let opts = RasterOptions {
        cell_size: Some(dx),
        ..Default::default()
    };
    let g = rasterise_particles(&data, &opts).unwrap();
    assert_eq!(g.get(3, 5), Some(Cell::Invading));
    assert_eq!(g.get(30, 5), Some(Cell::Defending));
    assert_eq!(g.count(Cell::Invading), 8 * 21);
}

#[test]
fn particle_errors_are_typed() {
    let p = [[0.0, 0.0], [1.0, 0.0]];
    assert!(matches!(
        ParticleData::new(&p, &[Phase::Invading], &[Kind::Fluid, Kind::Fluid]),
        Err(AnalysisError::InvalidParticles(_))
    ));
    assert!(ParticleData::new(&[], &[], &[]).is_err());
    assert!(ParticleData::new(&[[f64::NAN, 0.0]], &[Phase::Invading], &[Kind::Fluid]).is_err());
    let ph = [Phase::Invading; 2];
    let k = [Kind::Fluid; 2];
    let data = ParticleData::new(&p, &ph, &k).unwrap();
    let bad = RasterOptions {
        cell_size: Some(-1.0),
        ..Default::default()
    };
    assert!(matches!(
        rasterise_particles(&data, &bad),
        Err(AnalysisError::InvalidOption {
            option: "cell_size",
            ..
        })
    ));
    let bad = RasterOptions {
        size: Some([4, 4]),
        ..Default::default()
    };
    assert!(rasterise_particles(&data, &bad).is_err());
    let bad = RasterOptions {
        cell_size: Some(1e-12),
        ..Default::default()
    };
    assert!(
        rasterise_particles(&data, &bad).is_err(),
        "a 10^12-cell grid is refused"
    );
}

/// A grid drawn as text: cells by character, top row first, and the typed errors of ragged
/// or missing rows and of a bad cell size.
#[test]
fn grids_drawn_as_text_and_their_errors() {
    let g = LabelledGrid::from_rows(&["I.#", "..."], 5e-6, FlowDirection::PlusX).unwrap();
    assert_eq!((g.nx(), g.ny()), (3, 2));
    assert_eq!(g.get(0, 1), Some(Cell::Invading));
    assert_eq!(g.get(2, 1), Some(Cell::Solid));
    assert_eq!(g.get(0, 0), Some(Cell::Defending));
    let e = LabelledGrid::from_rows(&["I.#", ".."], 5e-6, FlowDirection::PlusX).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid grid: row 1 has 2 cells, the first row 3"
    );
    let e = LabelledGrid::from_rows(&[], 5e-6, FlowDirection::PlusX).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid grid: grid dimensions must be positive, got 0 × 0"
    );
    let e = LabelledGrid::from_rows(&["I"], -1.0, FlowDirection::PlusX).unwrap_err();
    assert!(matches!(e, AnalysisError::InvalidOption { .. }), "{e}");
}
