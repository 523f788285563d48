//! The drainage scenario of issue 8 end to end, on a reduced micromodel (1 × 2 posts of the
//! scaled Zhang subdomain of `configs/drainage.toml`, ~2.5k particles, Ca = 1e-2, M = 1):
//! the run stops itself at breakthrough plus the margin, and what it reports agrees with the
//! physics that holds whatever the pattern:
//!
//! * mass balance of the inlet: the capillary number measured from the invading volume
//!   (particles × 1/n0 over φ × width × t_bt) equals the requested one within 3 %;
//! * volume balance at breakthrough: the raster saturation of the porous region, times its pore
//!   volume, cannot exceed the injected volume Q t_bt (the rest sits in the inlet manifold);
//! * the drainage series is causal: the injected pore volumes grow linearly in time (constant
//!   rate) and the saturation never exceeds them;
//! * every reported observable is in its physical range, and the regime is one of the four.
//!
//! And a run interrupted before or after breakthrough, then resumed from its checkpoint,
//! reports what the uninterrupted run reports, bit for bit.

mod common;

use pfsph::cli::{RunOptions, RunStatus, Summary, run_scene};
use std::path::PathBuf;
use std::sync::OnceLock;

fn reduced_scene() -> String {
    let text = std::fs::read_to_string(common::config("drainage.toml")).expect("drainage.toml");
    let mut out = String::new();
    let mut replaced = 0;
    for line in text.lines() {
        let l = if line.starts_with("rows = ") {
            replaced += 1;
            "rows = 1".to_string()
        } else if line.starts_with("cols = ") {
            replaced += 1;
            "cols = 2".to_string()
        } else if line.starts_with("name = \"drainage\"") {
            replaced += 1;
            "name = \"drainage_reduced\"".to_string()
        } else {
            line.to_string()
        };
        out.push_str(&l);
        out.push('\n');
    }
    assert_eq!(replaced, 3, "configs/drainage.toml changed shape");
    out
}

/// The reduced scene written into a fresh folder `name`: (scene file, output folder).
fn fresh_run(name: &str) -> (PathBuf, PathBuf) {
    let dir = common::out_dir(name);
    std::fs::create_dir_all(&dir).unwrap();
    let scene_path = dir.join("scene_in.toml");
    std::fs::write(&scene_path, reduced_scene()).unwrap();
    (scene_path, dir.join("out"))
}

/// The uninterrupted run, made once per test binary: (summary, output folder, scene file).
fn reference() -> &'static (Summary, PathBuf, PathBuf) {
    static REF: OnceLock<(Summary, PathBuf, PathBuf)> = OnceLock::new();
    REF.get_or_init(|| {
        let (scene_path, out) = fresh_run("drainage_reduced");
        let loaded = pfsph::io::scene::load(&scene_path).expect("scene loads");
        let summary = run_scene(&loaded, &common::quiet(&out)).expect("run succeeds");
        (summary, out, scene_path)
    })
}

#[test]
fn reduced_drainage_stops_at_breakthrough_with_consistent_balances() {
    let (summary, out, scene_path) = reference();
    let loaded = pfsph::io::scene::load(scene_path).expect("scene loads");
    assert_eq!(summary.status, RunStatus::Completed, "{:?}", summary.error);
    for f in [
        "drainage.csv",
        "pattern.png",
        "summary.json",
        "snapshots.h5",
        "at_breakthrough.json",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let d = summary.drainage.as_ref().expect("drainage summary");
    let t_bt = d.breakthrough_time.expect("breakthrough reached");
    assert!(
        t_bt > 0.0 && t_bt < summary.time,
        "t_bt {t_bt}, end {}",
        summary.time
    );
    // Stopped by the breakthrough margin, not by time.end: end ≈ 1.1 t_bt.
    assert!(
        (summary.time / t_bt - 1.1).abs() < 0.02,
        "end {} vs 1.1 t_bt {}",
        summary.time,
        1.1 * t_bt
    );

    // Mass balance of the inlet.
    let rel = (d.ca_measured / d.ca_requested - 1.0).abs();
    assert!(
        rel < 0.03,
        "Ca measured {} vs requested {} ({:.2} %)",
        d.ca_measured,
        d.ca_requested,
        100.0 * rel
    );
    assert!((d.m - 1.0).abs() < 1e-12);
    assert!(d.reynolds > 1.0 && d.reynolds < 10.0, "Re {}", d.reynolds);
    // Weber numbers: We = ρv²w/σ = Re · Ca at M = 1 (μ_min = μ_n), on Δx scaled by Δx/w.
    assert!(
        (d.weber / (d.reynolds * d.ca_requested) - 1.0).abs() < 1e-12,
        "We {} against Re·Ca {}",
        d.weber,
        d.reynolds * d.ca_requested
    );
    // On Δx: ρ v² Δx/σ with v = Ca σ/μ_n from the scene's own fluids.
    let sc = &loaded.scene;
    let sigma = sc.interface.as_ref().expect("interface").sigma;
    let mu_n = sc.fluids[0].viscosity.unwrap() * sc.fluids[1].viscosity_ratio.unwrap();
    let rho = sc.fluids[1].density.min(sc.fluids[0].density);
    let v = d.ca_requested * sigma / mu_n;
    let we_dx = rho * v * v * sc.resolution.dx / sigma;
    assert!(
        (d.weber_particle / we_dx - 1.0).abs() < 1e-12,
        "We_dx {} against {we_dx}",
        d.weber_particle
    );
    assert!(d.weber_particle < d.weber);
    // Particle capillary number μ_max v Δx/(σ w) = We_Δx/Re at M = 1 (ρ v w = Re μ_min).
    assert!(
        (d.capillary_particle * d.reynolds / d.weber_particle - 1.0).abs() < 1e-12,
        "Ca_dx {} against We_dx/Re {}",
        d.capillary_particle,
        d.weber_particle / d.reynolds
    );

    // Observables at breakthrough in range.
    let b = d
        .at_breakthrough
        .as_ref()
        .expect("analysis at breakthrough");
    assert!(b.breakthrough);
    assert!(
        b.saturation > 0.3 && b.saturation < 0.95,
        "S_bt {}",
        b.saturation
    );
    assert!((0.0..1.0).contains(&b.trapped_fraction));
    assert!(b.swept_saturation >= b.saturation - 1e-12);
    // Detached invader: a share of the invader, the one- and two-cell part of it at most.
    let fr = &b.fragments;
    assert!(fr.invading_cells > 0 && fr.detached_cells <= fr.invading_cells);
    assert!(fr.unresolved_fraction <= fr.detached_fraction && fr.detached_fraction < 1.0);
    let regime = serde_json::to_value(b.regime).unwrap();
    assert!(
        [
            "viscous_fingering",
            "capillary_fingering",
            "stable",
            "crossover"
        ]
        .contains(&regime.as_str().unwrap_or("")),
        "regime {regime}"
    );

    // The series: constant-rate injection and saturation bounded by what was injected.
    let csv = std::fs::read_to_string(out.join("drainage.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() >= 5, "{} rows", rows.len());
    let rate: Vec<f64> = rows.iter().map(|r| r[9] / r[0]).collect();
    let mean = rate.iter().sum::<f64>() / rate.len() as f64;
    for (r, q) in rows.iter().zip(&rate) {
        assert!(
            (q / mean - 1.0).abs() < 0.05,
            "injection rate {q} PV/s at t = {} vs mean {mean}",
            r[0]
        );
        assert!(r[1] <= r[9] + 1e-9, "S {} > injected PV {}", r[1], r[9]);
    }
}

/// Interrupted once before breakthrough and once after it (in the margin before the stop),
/// each resumed from its checkpoint: the drainage summary (measured Ca from the invaded
/// volume since t = 0, breakthrough time, the analysis at breakthrough and at the end) and
/// the files are the uninterrupted run's, bit for bit. Before the fix the resumed run
/// counted the invaded volume from the resume (Ca measured 0.014 instead of 0.099 on a
/// quick-sweep point) and, resumed past breakthrough, lost the analysis at breakthrough.
#[test]
fn a_drainage_run_resumed_before_or_after_breakthrough_reports_the_uninterrupted_run() {
    let (reference, ref_out, _) = reference();
    let d_ref = reference.drainage.as_ref().expect("drainage summary");
    let t_bt = d_ref.breakthrough_time.expect("breakthrough reached");
    // The analysis times straddle breakthrough: stop halfway, and after 1.05 t_bt.
    let steps = reference.steps;
    let after_bt = (steps as f64 * 1.05 / 1.1).ceil() as u64;
    for (name, k) in [("before", steps / 2), ("after", after_bt)] {
        let (scene_path, out) = fresh_run(&format!("drainage_resume_{name}"));
        let loaded = pfsph::io::scene::load(&scene_path).expect("scene loads");
        let first = run_scene(
            &loaded,
            &RunOptions {
                interrupt_after_steps: Some(k),
                ..common::quiet(&out)
            },
        )
        .expect("first part runs");
        assert_eq!(
            first.status,
            RunStatus::Interrupted,
            "{name}: {:?}",
            first.error
        );
        assert_eq!(
            out.join("at_breakthrough.json").is_file(),
            first.time > t_bt,
            "{name}: interrupted at t = {} (t_bt {t_bt})",
            first.time
        );
        let copy = pfsph::io::scene::load(&out.join("scene.toml")).expect("scene copy loads");
        let resume = || {
            let opts = RunOptions {
                resume: true,
                ..common::quiet(&out)
            };
            run_scene(&copy, &opts)
        };
        if name == "after" {
            // Past breakthrough without its analysis: a clear error, and the folder still
            // resumes once the file is back.
            let kept = out.with_file_name("at_breakthrough.kept");
            std::fs::rename(out.join("at_breakthrough.json"), &kept).unwrap();
            let err = resume().expect_err("resume without at_breakthrough.json");
            let msg = format!("{err:#}");
            assert!(
                msg.starts_with(&format!(
                    "restoring the drainage monitor from the checkpoint: the checkpoint is past breakthrough (t = {t_bt:e} s) but its analysis {} cannot be read: ",
                    out.join("at_breakthrough.json").display()
                )),
                "{msg}"
            );
            std::fs::rename(&kept, out.join("at_breakthrough.json")).unwrap();
        }
        let resumed = resume().expect("resumed run");
        assert_eq!(
            resumed.status,
            RunStatus::Completed,
            "{name}: {:?}",
            resumed.error
        );
        assert_eq!(resumed.steps, steps, "{name}");
        let d = resumed.drainage.as_ref().expect("drainage summary");
        assert_eq!(
            serde_json::to_value(d).unwrap(),
            serde_json::to_value(d_ref).unwrap(),
            "{name}: the drainage summary differs (Ca measured {} against {})",
            d.ca_measured,
            d_ref.ca_measured
        );
        for f in [
            "drainage.csv",
            "series.csv",
            "final.csv",
            "at_breakthrough.json",
        ] {
            assert!(
                std::fs::read(out.join(f)).unwrap() == std::fs::read(ref_out.join(f)).unwrap(),
                "{name}: {f} differs from the uninterrupted run's"
            );
        }
    }
}

/// `pfsph baseline` grows its statistical pattern on the region a drainage run analyses: the
/// porous region at Δx, without the 40 µm manifolds (5 µm cells: origin 40 µm, 64 × 48 cells
/// over the 320 µm × 240 µm of 2 × 4 posts), so a baseline's
/// box sizes (from the pore size) and dimension are measured like a run's. Compact growth
/// then fills the pore space to breakthrough, the manifolds no longer counted in it.
#[test]
fn baselines_grow_on_the_region_a_drainage_run_analyses() {
    let loaded = pfsph::io::scene::load(&common::config("drainage.toml")).expect("scene loads");
    let (pattern, report) =
        pfsph::cli::commands::baseline::baseline(&loaded, "compact", 1, None).expect("baseline");
    let g = &report.grid;
    assert!(
        (g.origin[0] - 4.0e-5).abs() < 1e-12,
        "origin {:?}",
        g.origin
    );
    assert_eq!((g.nx, g.ny), (64, 48));
    assert!(pattern.breakthrough);
    assert!(
        report.swept_saturation > 0.9,
        "compact growth fills {} of the pore space",
        report.swept_saturation
    );
}

/// `pfsph baseline --model ipt --noise 0`: the thresholds are the medium's own entry
/// pressures, so the pattern no longer depends on the seed (quasi-static drainage of this
/// one pore space), while the default spread (η = 0.3) gives each seed its own pattern.
/// `--noise` with another model, and a negative spread, are errors that name the option.
#[test]
fn ipt_without_noise_is_the_media_own_quasi_static_drainage() {
    let loaded = pfsph::io::scene::load(&common::config("drainage.toml")).expect("scene loads");
    let run = |seed, noise| {
        pfsph::cli::commands::baseline::baseline(&loaded, "ipt", seed, noise).expect("baseline")
    };
    let (a, ra) = run(1, Some(0.0));
    let (b, _) = run(7, Some(0.0));
    assert!(a.breakthrough);
    assert_eq!(a.grid, b.grid, "η = 0: the seed must not matter");
    let (c, _) = run(1, None);
    let (d, _) = run(7, None);
    assert_ne!(c.grid, d.grid, "η = 0.3: two seeds must differ");
    assert!(
        ra.swept_saturation > 0.0 && ra.swept_saturation < 1.0,
        "swept saturation {}",
        ra.swept_saturation
    );
    let err = pfsph::cli::commands::baseline::baseline(&loaded, "dla", 1, Some(0.0))
        .expect_err("--noise with dla");
    assert_eq!(
        err.to_string(),
        "--noise: applies to --model ipt only (the spread of its pore radii), not to --model dla"
    );
    let err = pfsph::cli::commands::baseline::baseline(&loaded, "ipt", 1, Some(-1.0))
        .expect_err("negative noise");
    assert_eq!(
        err.to_string(),
        "--noise: must be a finite number ≥ 0 (0: no noise), got -1"
    );
}

/// The set-up warns about breakup below Δx by the viscous stress (particle capillary number
/// μ_max vΔx/(σw) > 1) where the inertia alone would not: the default scene at M = 0.1 and
/// Ca = 1 with water of 0.2 Pa s (Ca_w = 10, v = 1 m/s, We_Δx = 0.25) warns with that
/// number and not the Weber one; the default scene (Ca = 10^-2, M = 1) warns with neither.
#[test]
fn the_set_up_warns_when_the_viscous_stress_can_tear_particles_off_the_invader() {
    let text = std::fs::read_to_string(common::config("drainage.toml")).expect("drainage.toml");
    let edits = [
        (
            "viscosity = 9.0e-4          # Pa",
            "viscosity = 0.2             # Pa",
        ),
        (
            "viscosity_ratio = 1.0       # M",
            "viscosity_ratio = 0.1       # M",
        ),
        (
            "capillary_number = 1.0e-2   # Ca",
            "capillary_number = 1.0      # Ca",
        ),
    ];
    let mut edited = text.clone();
    for (from, to) in edits {
        assert_eq!(
            edited.matches(from).count(),
            1,
            "drainage.toml changed shape: {from}"
        );
        edited = edited.replace(from, to);
    }
    let dir = common::out_dir("drainage_viscous_breakup");
    std::fs::create_dir_all(&dir).unwrap();
    let notes = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let loaded = pfsph::io::scene::load(&path).expect("scene loads");
        pfsph::cli::setup::setup::<2>(&loaded)
            .expect("setup")
            .info
            .notes
    };
    let fast = notes("fast.toml", &edited);
    let viscous: Vec<&String> = fast
        .iter()
        .filter(|n| {
            n.starts_with("warning: the particle capillary number μvΔx/(σw) of the injection is ")
        })
        .collect();
    assert_eq!(viscous.len(), 1, "{fast:?}");
    // Ca_w Δx/w with Ca_w = 10, Δx = 5 µm and the narrowest throat above 12.8 µm (the ±12 %
    // post disorder) and below the nominal 20 µm: between 2.5 and 3.9.
    let value: f64 = viscous[0]
        .trim_start_matches("warning: the particle capillary number μvΔx/(σw) of the injection is ")
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(value > 2.5 && value < 3.9, "Ca_dx {value}");
    assert!(
        !fast.iter().any(|n| n.contains("particle Weber number")),
        "{fast:?}"
    );
    let default = notes("default.toml", &text);
    assert!(
        !default.iter().any(|n| n.contains("particle capillary number") || n.contains("particle Weber number")),
        "{default:?}"
    );
}
