//! The Zhang et al. (2011) preset: analytic and sampled porosity at the default
//! resolution, throats, pore bodies and the solid-shell savings (docs/geometry.md).

use pfsph_geometry::measures::throats::circle_throats;
use pfsph_geometry::{PorosityMethod, SampleOptions, Zhang2011, report, sample};

#[test]
fn preset_porosity_is_0_39_and_exact() {
    let m = Zhang2011::default().build().unwrap();
    let p = m.porosity();
    assert_eq!(p.method, PorosityMethod::Exact);
    let expect = 1.0 - std::f64::consts::PI * 150.0f64.powi(2) / 340.0f64.powi(2);
    assert!(
        (p.porous_region - expect).abs() < 1e-12,
        "{}",
        p.porous_region
    );
    assert!((p.porous_region - 0.39).abs() < 0.01);
    assert!((expect - 0.388531).abs() < 1e-6);
    // Domain porosity: the manifolds (one spacing each, of a 10-column region) are open.
    let region = m.porous_region().area();
    let dom = m.domain().area();
    let solid = (1.0 - expect) * region;
    assert!((p.domain - (1.0 - solid / dom)).abs() < 1e-12);
}

#[test]
fn preset_geometry_half_posts_and_throats() {
    let z = Zhang2011::default();
    let m = z.build().unwrap();
    let d = m.domain();
    assert!((d.height() - 6.0 * 340e-6).abs() < 1e-15);
    assert!((d.width() - 12.0 * 340e-6).abs() < 1e-15);
    // 10 columns × (5 whole + 2 half) posts.
    assert_eq!(m.solids().len(), 70);
    let t = circle_throats(&m).unwrap();
    // 6 vertical gaps per column × 10 + 9 column gaps × 5 whole-post rows.
    assert_eq!(t.len(), 105);
    for th in &t {
        assert!((th.width - 40e-6).abs() < 1e-15, "{th:?}");
    }
}

#[test]
fn preset_scaling_and_throat_override() {
    let z = Zhang2011 {
        scale: 2.0,
        ..Zhang2011::default()
    };
    let m = z.build().unwrap();
    assert!((m.domain().height() - 2.0 * 6.0 * 340e-6).abs() < 1e-15);
    assert!((m.porosity().porous_region - Zhang2011::published_porosity()).abs() < 1e-12);
    assert!(m.notes().iter().any(|n| n.contains("scaled by 2")));
    let z = Zhang2011 {
        throat: Some(60e-6),
        ..Zhang2011::default()
    };
    let m = z.build().unwrap();
    let expect = 1.0 - std::f64::consts::PI * 150e-6f64.powi(2) / 360e-6f64.powi(2);
    assert!((m.porosity().porous_region - expect).abs() < 1e-12);
    assert!(
        m.notes()
            .iter()
            .any(|n| n.contains("throat overridden to 6e-5 m"))
    );
    assert!((z.default_dx() - 7.5e-6).abs() < 1e-18);
}

#[test]
fn sampled_porosity_within_one_percent_at_default_resolution() {
    let z = Zhang2011::default();
    let m = z.build().unwrap();
    let dx = z.default_dx();
    assert!((dx - 5e-6).abs() < 1e-18);
    let s = sample(&m, &SampleOptions::new(dx, 4.0 * dx)).unwrap();
    let r = report(&m, &s).unwrap();
    assert!(
        r.porosity_sampled_rel_error.abs() < 0.01,
        "{}",
        r.porosity_sampled_rel_error
    );
    // Measured (docs/geometry.md): −3.2e-4.
    assert!(
        r.porosity_sampled_rel_error.abs() < 1e-3,
        "{}",
        r.porosity_sampled_rel_error
    );
    assert!(r.connected);
    assert_eq!(r.fluid_dropped, 0);
    // Depth-limited shell against a complete filling (h = 4 dx).
    assert_eq!(r.particles.fluid, 163_248);
    assert_eq!(r.particles.solid, 44_368);
    assert_eq!(r.solid_filled_equivalent, 172_048);
    assert_eq!(r.solid_saved, 127_680);
    // Throats exact, pore bodies: 9 × 6 interior bodies of radius a/√2 − r = 90.42 µm
    // (raster estimate within one cell of dx/2).
    assert_eq!(r.throats.unwrap().count, 105);
    assert!((r.throat_min.unwrap() - 40e-6).abs() < 1e-15);
    let pores = r.pores.unwrap();
    assert_eq!(pores.count, 54);
    let exact = 340e-6 / 2f64.sqrt() - 150e-6;
    assert!(
        (pores.mean - exact).abs() < 0.5 * dx,
        "{} vs {exact}",
        pores.mean
    );
}

#[test]
fn disordered_posts_are_seeded_bounded_and_keep_the_throats_open() {
    // The scaled quick-tier subdomain: 60 µm posts, 20 µm throats, 2 × 4 posts.
    let base = Zhang2011 {
        rows: 2,
        cols: 4,
        scale: 0.2,
        throat: Some(20e-6),
        manifold: Some(40e-6),
        ..Zhang2011::default()
    };
    let z = Zhang2011 {
        post_jitter: 0.12,
        seed: 1,
        ..base
    };
    let d = z.post_diameters().unwrap();
    // 4 columns × (2 whole + 2 half) posts.
    assert_eq!(d.len(), 16);
    let d0 = 60e-6;
    for &x in &d {
        assert!((x / d0 - 1.0).abs() <= 0.12, "{x}");
    }
    // Not all equal, seeded (same seed, same posts), another seed other posts.
    assert!(d.iter().any(|&x| (x - d[0]).abs() > 1e-7));
    assert_eq!(d, z.post_diameters().unwrap());
    assert_ne!(d, Zhang2011 { seed: 2, ..z }.post_diameters().unwrap());
    // No disorder: the regular array, bit for bit.
    assert!(
        base.post_diameters()
            .unwrap()
            .iter()
            .all(|&x| x == base.diameter())
    );
    assert_eq!(
        format!("{:?}", base.build().unwrap().solids()),
        format!(
            "{:?}",
            Zhang2011 {
                post_jitter: 0.0,
                seed: 7,
                ..base
            }
            .build()
            .unwrap()
            .solids()
        )
    );
    // The narrowest throat stays at or above t − jitter·d, and so above t/2; the regular
    // array has every throat at t.
    let m = z.build().unwrap();
    assert!(
        m.notes()
            .iter()
            .any(|n| n.contains("disordered: post diameters × (1 ± 0.12)"))
    );
    let lo = circle_throats(&m)
        .unwrap()
        .iter()
        .fold(f64::INFINITY, |a, th| a.min(th.width));
    assert!(lo >= 20e-6 - 0.12 * d0 - 1e-12 && lo > 10e-6, "{lo}");
    assert!(lo < 20e-6 - 1e-6, "{lo}");
}
