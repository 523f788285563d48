//! Writes the two-drop sessile scene of `configs/contact_angle.toml` for another target
//! angle (docs/validation.md, Calibration): drops of equivalent radius 10 Δx started 15°
//! below and above θ, the beading phase as the drop.
//!
//! `cargo run --release -p pfsph-calibrate --example contact_angle_scene -- <theta_deg> [template] > scene.toml`
use pfsph_calibrate::sessile_drop::sessile_scene_text;

fn main() {
    let mut args = std::env::args().skip(1);
    let theta: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or_else(|| {
        eprintln!("usage: contact_angle_scene <theta_deg> [template.toml]");
        std::process::exit(2)
    });
    let template = args.next().unwrap_or_else(|| {
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../configs/contact_angle.toml"
        )
        .into()
    });
    let text = std::fs::read_to_string(&template).unwrap_or_else(|e| {
        eprintln!("{template}: {e}");
        std::process::exit(1)
    });
    match sessile_scene_text(&text, theta, 15.0, 1.0e-4, [2.4e-4, 7.2e-4]) {
        Ok(s) => print!("{s}"),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1)
        }
    }
}
