//! Every error the crate can return for bad input, with its exact message (a fixture per
//! error, as in lumol).

use std::path::Path;

use pfsph_geometry::{
    Aabb, Circle, GeometryError, Lattice, LatticeKind, Medium, MediumSpec, RandomPacking,
    Rectangle, RenderOptions, SampleOptions, SideWalls, SizeDistribution, Solid, SolidColour,
    SurfaceRule, Zhang2011, mask_from_png_bytes, mask_from_png_file, render_png, sample,
    write_mask_png,
};

fn msg<T: std::fmt::Debug>(r: Result<T, GeometryError>) -> String {
    r.unwrap_err().to_string()
}

fn spec(text: &str) -> Result<Medium, GeometryError> {
    toml::from_str::<MediumSpec>(text)
        .unwrap_or_else(|e| panic!("{e}"))
        .build(Path::new("/scenes"))
}

fn png(pixels: &[u8], w: u32, h: u32) -> Vec<u8> {
    let img = image::GrayImage::from_raw(w, h, pixels.to_vec()).unwrap();
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

#[test]
fn invalid_parameters_name_key_and_value() {
    assert_eq!(
        msg(Circle::new([0.0, 0.0], -1e-4)),
        "invalid parameter `radius` = -0.0001: must be a positive, finite length in metres"
    );
    assert_eq!(
        msg(spec("kind = \"zhang2011\"\nrows = 0")),
        "invalid parameter `rows` = 0: must be at least 1"
    );
    assert_eq!(
        msg(spec("kind = \"zhang2011\"\ncols = 0")),
        "invalid parameter `cols` = 0: must be at least 1"
    );
    assert_eq!(
        msg(spec("kind = \"zhang2011\"\nscale = -2")),
        "invalid parameter `scale` = -2: must be a positive, finite factor"
    );
    assert_eq!(
        msg(spec("kind = \"zhang2011\"\nthroat = 0")),
        "invalid parameter `throat` = 0: must be a positive, finite length in metres"
    );
    // Published proportions: half the throat / diameter = 20 µm / 300 µm = 0.0667.
    for bad in ["0.1", "-0.01"] {
        assert_eq!(
            msg(spec(&format!("kind = \"zhang2011\"\npost_jitter = {bad}"))),
            format!(
                "invalid parameter `post_jitter` = {bad}: must be ≥ 0 with post_jitter × diameter below half the throat (2e-5 m / 3e-4 m = 0.0667)"
            )
        );
    }
    assert_eq!(
        msg(spec("kind = \"zhang2011\"\nmanifold = -1e-4")),
        "invalid parameter `manifold` = -0.0001: must be a non-negative, finite length in metres"
    );
    assert_eq!(
        msg(spec(
            "kind = \"square\"\ndiameter = 0\nthroat = 2e-5\nrows = 2\ncols = 3"
        )),
        "invalid parameter `diameter` = 0: must be a positive, finite length in metres"
    );
    assert_eq!(
        msg(spec(
            "kind = \"hexagonal\"\ndiameter = 1e-4\nthroat = -2e-5\nrows = 2\ncols = 3"
        )),
        "invalid parameter `throat` = -0.00002: must be a positive, finite length in metres"
    );
    assert_eq!(
        msg(spec(
            "kind = \"staggered\"\ndiameter = 1e-4\nthroat = 2e-5\nrows = 2\ncols = 3\ninlet_manifold = -1"
        )),
        "invalid parameter `inlet_manifold` = -1: must be a non-negative, finite length in metres"
    );
    let random = |extra: &str| {
        spec(&format!(
            "kind = \"random\"\nlength = 1e-3\nwidth = 5e-4\nmin_throat = 2e-5\nseed = 1\n{extra}"
        ))
    };
    assert_eq!(
        msg(random(
            "porosity = 1.5\ndiameter = { distribution = \"fixed\", diameter = 1e-4 }"
        )),
        "invalid parameter `porosity` = 1.5: must lie strictly between 0 and 1"
    );
    assert_eq!(
        msg(random(
            "porosity = 0.7\ndiameter = { distribution = \"uniform\", min = 1e-4, max = 5e-5 }"
        )),
        "invalid parameter `diameter.max` = 0.00005: must be at least diameter.min = 0.0001"
    );
    assert_eq!(
        msg(random(
            "porosity = 0.7\ndiameter = { distribution = \"lognormal\", median = 1e-4, sigma = -1, min = 5e-5, max = 2e-4 }"
        )),
        "invalid parameter `diameter.sigma` = -1: must be finite and non-negative"
    );
    assert_eq!(
        msg(random(
            "porosity = 0.7\ndiameter = { distribution = \"lognormal\", median = 3e-4, sigma = 0.2, min = 5e-5, max = 2e-4 }"
        )),
        "invalid parameter `diameter.median` = 0.0003: must lie in [diameter.min, diameter.max] = [0.00005, 0.0002]"
    );
    assert_eq!(
        msg(random(
            "porosity = 0.7\ndiameter = { distribution = \"fixed\", diameter = 5e-4 }"
        )),
        "invalid parameter `width` = 0.0005: must exceed the largest diameter plus two minimum throats (0.00054 m)"
    );
    assert_eq!(
        msg(random(
            "porosity = 0.7\nattempts_per_grain = 0\ndiameter = { distribution = \"fixed\", diameter = 1e-4 }"
        )),
        "invalid parameter `attempts_per_grain` = 0: must be at least 1"
    );
    assert_eq!(
        msg(spec(
            "kind = \"shapes\"\nlength = 1.0\nwidth = 1.0\n[[solids]]\nshape = \"circle\"\ncenter = [0.5, 0.5]\nradius = 0"
        )),
        "invalid parameter `solids[0].radius` = 0: must be a positive, finite length in metres"
    );
    assert_eq!(
        msg(spec(
            "kind = \"shapes\"\nlength = 1.0\nwidth = 1.0\n[[solids]]\nshape = \"union\"\nof = [{ shape = \"rectangle\", min = [0.4, 0.2], max = [0.3, 0.5] }]"
        )),
        "invalid parameter `solids[0].of[0].max[0]` = 0.3: must exceed min[0] = 0.4"
    );
    assert_eq!(
        msg(spec(
            "kind = \"shapes\"\nlength = 1.0\nwidth = 1.0\n[[solids]]\nshape = \"polygon\"\nvertices = [[0.2, 0.2], [0.6, 0.6], [0.6, 0.2], [0.2, 0.6]]"
        )),
        "invalid parameter `solids[0].vertices` = edges 0 and 2 cross: the polygon must be simple (no crossing or touching edges)"
    );
    assert_eq!(
        msg(spec(
            "kind = \"shapes\"\nlength = 1.0\nwidth = 1.0\n[[solids]]\nshape = \"union\"\nof = []"
        )),
        "invalid parameter `solids[0]` = []: a union or intersection needs at least one solid"
    );
    assert_eq!(
        msg(spec(
            "kind = \"shapes\"\nlength = 1.0\nwidth = 1.0\n[[solids]]\nshape = \"intersection\"\nof = [{ shape = \"circle\", center = [0.2, 0.5], radius = 0.1 }, { shape = \"circle\", center = [0.8, 0.5], radius = 0.1 }]"
        )),
        "invalid parameter `solids[0]` = [NaN, NaN] × [NaN, NaN] m: the solid's bounding box must be finite and non-empty (an intersection of disjoint solids is empty)"
    );
    assert_eq!(
        msg(spec("kind = \"shapes\"\nlength = -1.0\nwidth = 1.0")),
        "invalid parameter `length` = -1: must be a positive, finite length in metres"
    );
    assert_eq!(
        msg(Medium::new(Aabb::new(0.0, 1.0, 0.0, 1.0), 0.5, 0.5, vec![])),
        "invalid parameter `inlet_manifold + outlet_manifold` = 1: the manifolds must leave a porous region: their sum must be below the domain length 1 m"
    );
    assert_eq!(
        msg(Medium::new(Aabb::new(0.0, 1.0, 1.0, 1.0), 0.0, 0.0, vec![])),
        "invalid parameter `domain` = [0, 1] × [1, 1] m: must be finite with x_max > x_min and y_max > y_min"
    );
}

#[test]
fn sampling_options_are_checked() {
    let m = Zhang2011 {
        rows: 1,
        cols: 1,
        ..Zhang2011::default()
    }
    .build()
    .unwrap();
    assert_eq!(
        msg(sample(&m, &SampleOptions::new(0.0, 1e-5))),
        "invalid parameter `dx` = 0: must be a positive, finite length in metres"
    );
    assert_eq!(
        msg(sample(&m, &SampleOptions::new(5e-6, -1e-5))),
        "invalid parameter `solid_depth` = -0.00001: must be a non-negative, finite length in metres"
    );
    assert_eq!(
        msg(sample(
            &m,
            &SampleOptions::new(5e-6, 2e-5).with_wall_extension(f64::NAN, 0.0)
        )),
        "invalid parameter `wall_extension[0]` = NaN: must be a non-negative, finite length in metres"
    );
    assert_eq!(
        msg(sample(
            &m,
            &SampleOptions::new(5e-6, 2e-5)
                .with_surface_rule(SurfaceRule::Compress { band: Some(2e-6) })
        )),
        "invalid parameter `surface_rule.band` = 0.000002: must be finite and exceed dx/2 = 0.0000025"
    );
    assert_eq!(
        msg(sample(&m, &SampleOptions::new(2e-3, 4e-3))),
        "invalid parameter `dx` = 0.002: must be smaller than the domain [0, 1.02e-3] × [0, 6.8e-4] m"
    );
    assert_eq!(
        msg(sample(&m, &SampleOptions::new(1e-3, 4e-3))),
        "invalid parameter `dx` = 0.001: leaves no fluid particle in the domain [0, 1.02e-3] × [0, 6.8e-4] m"
    );
    assert_eq!(
        msg(sample(&m, &SampleOptions::new(1e-8, 4e-8))),
        "sampling lattice: 6936816000 cells exceed the limit of 268435456; use a coarser resolution"
    );
    assert_eq!(
        msg(m.rasterize(-1.0)),
        "invalid parameter `cell` = -1: must be a positive, finite length in metres"
    );
    assert_eq!(
        msg(render_png(
            &m,
            None,
            &RenderOptions {
                pixel_size: Some(1e-9),
                ..RenderOptions::default()
            }
        )),
        "rendered image: 762960000000 cells exceed the limit of 40000000; use a coarser resolution"
    );
}

#[test]
fn solid_in_manifold_is_refused() {
    let c = Circle::new([0.05, 0.5], 0.1).unwrap();
    assert_eq!(
        msg(Medium::new(
            Aabb::new(0.0, 1.0, 0.0, 1.0),
            0.1,
            0.0,
            vec![Solid::Circle(c)]
        )),
        "solid #0 spans x in [-0.05, 0.15000000000000002] m, outside the porous region x in [0.1, 1] m (grains may not enter the manifolds)"
    );
}

#[test]
fn disconnected_medium_is_refused() {
    let wall = Solid::Rectangle(Rectangle::new([0.4, -0.1], [0.5, 1.1]).unwrap());
    let m = Medium::new(Aabb::new(0.0, 1.0, 0.0, 1.0), 0.1, 0.1, vec![wall]).unwrap();
    assert_eq!(
        msg(sample(&m, &SampleOptions::new(0.01, 0.04))),
        "no open pore path from the inlet (x = 0 m) to the outlet (x = 1 m) at resolution 0.01 m"
    );
    assert_eq!(
        msg(m.check(0.02)),
        "no open pore path from the inlet (x = 0 m) to the outlet (x = 1 m) at resolution 0.02 m"
    );
}

#[test]
fn packing_failure_is_explained() {
    let p = RandomPacking {
        length: 1e-3,
        width: 1e-3,
        inlet_manifold: 0.0,
        outlet_manifold: 0.0,
        diameter: SizeDistribution::Fixed { diameter: 1e-4 },
        min_throat: 1e-5,
        porosity: 0.3,
        seed: 1,
        attempts_per_grain: 100,
    };
    let m = msg(p.build());
    assert!(m.starts_with("random packing failed: placed "), "{m}");
    assert!(m.contains(" of 89 grains (porosity "), "{m}");
    assert!(m.ends_with(
        "target 0.3000); grain of diameter 0.0001 m found no free spot in 100 attempts; lower the target solid fraction, `min_throat` or the grain size"
    ), "{m}");
}

#[test]
fn image_errors_name_file_and_value() {
    let dir = std::env::temp_dir().join(format!("pfsph-geometry-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let missing = dir.join("missing.png");
    assert_eq!(
        msg(mask_from_png_file(&missing, 1e-5, SolidColour::Black)),
        format!("file not found: {}", missing.display())
    );
    assert_eq!(
        msg(mask_from_png_file(&dir, 1e-5, SolidColour::Black)),
        format!(
            "cannot read {}: Is a directory (os error 21)",
            dir.display()
        )
    );
    let text = dir.join("notes.png");
    std::fs::write(&text, b"this is not a png").unwrap();
    assert_eq!(
        msg(mask_from_png_file(&text, 1e-5, SolidColour::Black)),
        format!(
            "{} is not a readable PNG image: Format error decoding Png: Invalid PNG signature.",
            text.display()
        )
    );
    let good = png(&[0, 255, 255, 0], 2, 2);
    let truncated = &good[..good.len() - 20];
    assert_eq!(
        msg(mask_from_png_bytes(
            truncated,
            "cut.png",
            1e-5,
            SolidColour::Black
        )),
        "cut.png is not a readable PNG image: unexpected end of file"
    );
    assert_eq!(
        msg(mask_from_png_bytes(&good, "a.png", 0.0, SolidColour::Black)),
        "a.png: pixel size must be a positive, finite length in metres, got 0"
    );
    assert_eq!(
        msg(mask_from_png_bytes(
            &good,
            "a.png",
            -1e-5,
            SolidColour::Black
        )),
        "a.png: pixel size must be a positive, finite length in metres, got -0.00001"
    );
    assert_eq!(
        msg(mask_from_png_file(
            &missing,
            f64::INFINITY,
            SolidColour::Black
        )),
        format!(
            "{}: pixel size must be a positive, finite length in metres, got inf",
            missing.display()
        )
    );
    let black = png(&[0, 0, 0, 10], 2, 2);
    assert_eq!(
        msg(mask_from_png_bytes(
            &black,
            "black.png",
            1e-5,
            SolidColour::Black
        )),
        "black.png: all 4 pixels are solid (solid colour = black, threshold at mid-grey); the medium has no pore space"
    );
    assert_eq!(
        msg(mask_from_png_bytes(
            &black,
            "black.png",
            1e-5,
            SolidColour::White
        )),
        "black.png: all 4 pixels are pore (solid colour = white, threshold at mid-grey); check which colour is solid"
    );
    let image_spec = spec(&format!(
        "kind = \"image\"\npath = \"{}\"\npixel_size = 1e-5",
        missing.display()
    ));
    assert_eq!(
        msg(image_spec),
        format!("file not found: {}", missing.display())
    );
    let rel = spec("kind = \"image\"\npath = \"m.png\"\npixel_size = 1e-5");
    assert_eq!(msg(rel), "file not found: /scenes/m.png");
    let mask = pfsph_geometry::PixelMask::new([0.0, 0.0], 1.0, 2, 1, vec![true, false]).unwrap();
    let out = dir.join("no-such-dir").join("m.png");
    assert_eq!(
        msg(write_mask_png(&mask, &out, SolidColour::Black)),
        format!(
            "cannot write {}: No such file or directory (os error 2)",
            out.display()
        )
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn masks_are_checked() {
    assert_eq!(
        msg(pfsph_geometry::PixelMask::new(
            [0.0, 0.0],
            1.0,
            2,
            2,
            vec![true; 3]
        )),
        "invalid parameter `solid` = 3 values: expected nx·ny = 4"
    );
    let all = pfsph_geometry::PixelMask::new([0.0, 0.0], 1.0, 2, 2, vec![true; 4]).unwrap();
    assert_eq!(
        msg(pfsph_geometry::RasterShape::new(all)),
        "invalid parameter `mask` = 4 solid of 4 cells: a mask needs both solid and pore cells"
    );
}

#[test]
fn lattice_direct_api_is_checked() {
    let l = Lattice {
        kind: LatticeKind::Square,
        diameter: 1.0,
        throat: f64::NAN,
        rows: 1,
        cols: 1,
        inlet_manifold: 0.0,
        outlet_manifold: 0.0,
        side_walls: SideWalls::HalfPosts,
    };
    assert_eq!(
        msg(l.build()),
        "invalid parameter `throat` = NaN: must be a positive, finite length in metres"
    );
}
