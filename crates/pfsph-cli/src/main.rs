//! The `pfsph` command.

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use pfsph_cli::driver::{RunOptions, RunStatus, run_scene};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "pfsph",
    version,
    about = "Pair-wise force SPH for two-phase flow in porous media"
)]
struct Cli {
    /// Number of threads (default: all cores).
    #[arg(long, global = true)]
    threads: Option<usize>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scene and write its results to an output directory.
    Run {
        /// Scene file (TOML). Optional with --resume (the copy in the output directory is used).
        scene: Option<PathBuf>,
        /// Output directory.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Continue the run in this output directory from its checkpoint.
        #[arg(long, value_name = "DIR")]
        resume: Option<PathBuf>,
        /// No progress bar or log lines.
        #[arg(long)]
        quiet: bool,
        /// Stop as if interrupted after this many steps (for testing restarts).
        #[arg(long, hide = true)]
        interrupt_after_steps: Option<u64>,
    },
    /// Render a scene's porous medium and report porosity, particle counts and throats.
    Geometry {
        /// Scene file (TOML) with a [geometry.medium].
        scene: PathBuf,
        /// Write a picture of the medium and its particles here.
        #[arg(long)]
        png: Option<PathBuf>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Pair-wise force strengths for a surface tension and contact angle (and, with
    /// --measure, the σ and θ the solver actually gives).
    Calibrate {
        /// Interfacial tension σ (N/m).
        #[arg(long)]
        sigma: f64,
        /// Static contact angle through the wetting fluid (degrees).
        #[arg(long = "theta-deg")]
        theta_deg: f64,
        /// Particle spacing Δx (m).
        #[arg(long)]
        dx: f64,
        /// Support radius over Δx.
        #[arg(long = "h-over-dx", default_value_t = 4.0)]
        h_over_dx: f64,
        /// SPH kernel of the runs: quintic, wendland_c2 or cubic_spline (the recorded
        /// correction and the measurement depend on it).
        #[arg(long, default_value = "quintic")]
        kernel: String,
        /// Run static and sessile drops to measure σ and θ (minutes).
        #[arg(long)]
        measure: bool,
        /// With --measure: the quick (smaller, shorter) measurement.
        #[arg(long)]
        quick: bool,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Displacement observables and regime of a run's final state or of an image.
    Analyze {
        /// A run's output directory (with final.csv) or a PNG image.
        input: PathBuf,
        /// Phase index of the invading fluid in a run.
        #[arg(long, default_value_t = 1)]
        invading_phase: u8,
        /// Image: colour of the invading phase (name or #rrggbb).
        #[arg(long, default_value = "blue")]
        invading_colour: String,
        /// Image: colour of the solid (name, #rrggbb, or none).
        #[arg(long, default_value = "black")]
        solid_colour: String,
        /// Image: pixel size (m).
        #[arg(long, default_value_t = 1.0)]
        pixel_size: f64,
        /// Flow direction: +x, -x, +y or -y.
        #[arg(long, default_value = "+x", allow_hyphen_values = true)]
        flow: String,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// A statistical baseline pattern (DLA, IPT, compact growth) on a scene's medium.
    Baseline {
        /// dla, ipt or compact.
        #[arg(long)]
        model: String,
        /// Scene file with a [geometry.medium].
        scene: PathBuf,
        /// Random seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// IPT only: relative spread η of the pore radii (default 0.3); 0 invades in the
        /// order of the medium's own entry pressures (its quasi-static drainage).
        #[arg(long)]
        noise: Option<f64>,
        /// Write the pattern as a PNG.
        #[arg(long)]
        png: Option<PathBuf>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Validate a scene and print the derived quantities without running it.
    Check {
        /// Scene file (TOML).
        scene: PathBuf,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
}

fn main() -> ExitCode {
    match real_main() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("pfsph: error: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn real_main() -> Result<ExitCode> {
    let cli = Cli::parse();
    if let Some(n) = cli.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("configuring the thread pool")?;
    }
    match cli.command {
        Command::Run {
            scene,
            out,
            resume,
            quiet,
            interrupt_after_steps,
        } => {
            let (out, resume_flag) = match (&out, &resume) {
                (Some(_), Some(_)) => anyhow::bail!("give either --out or --resume, not both"),
                (Some(o), None) => (o.clone(), false),
                (None, Some(r)) => (r.clone(), true),
                (None, None) => anyhow::bail!("give --out <dir> (or --resume <dir>)"),
            };
            let scene_path = match (scene, resume_flag) {
                (Some(s), _) => s,
                (None, true) => out.join("scene.toml"),
                (None, false) => anyhow::bail!("give a scene file"),
            };
            let loaded = pfsph_io::scene::load(&scene_path)?;
            let summary = run_scene(
                &loaded,
                &RunOptions {
                    out: out.clone(),
                    quiet,
                    resume: resume_flag,
                    interrupt_after_steps,
                },
            )?;
            if !quiet {
                eprintln!(
                    "pfsph: {:?} after {} steps, t = {:.6e} s, {:.1} s wall, {:.3e} particle-steps/s on {} threads",
                    summary.status,
                    summary.steps,
                    summary.time,
                    summary.wall_seconds,
                    summary.particle_steps_per_second,
                    summary.threads
                );
                for v in &summary.validation {
                    eprintln!(
                        "  [{}] {}: {:.4e} (reference {:.4e} ± {:.2e})",
                        if v.passed { "pass" } else { "FAIL" },
                        v.name,
                        v.value,
                        v.reference,
                        v.tolerance
                    );
                }
                eprintln!("pfsph: results in {}", out.display());
            }
            Ok(match summary.status {
                RunStatus::Completed if summary.all_passed => ExitCode::SUCCESS,
                RunStatus::Completed => ExitCode::from(3),
                RunStatus::Interrupted => ExitCode::from(130),
                RunStatus::Failed => {
                    if let Some(e) = &summary.error {
                        eprintln!("pfsph: error: {e}");
                    }
                    ExitCode::from(1)
                }
            })
        }
        Command::Geometry { scene, png, json } => {
            let loaded = pfsph_io::scene::load(&scene)?;
            let report = pfsph_cli::commands::geometry(&loaded, png.as_deref())?;
            if json {
                println!("{}", serde_json::to_string_pretty(&report)?);
            } else {
                println!("{report}");
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Calibrate {
            sigma,
            theta_deg,
            dx,
            h_over_dx,
            kernel,
            measure,
            quick,
            json,
        } => {
            let r = pfsph_cli::commands::calibrate::calibrate(
                sigma, theta_deg, dx, h_over_dx, &kernel, measure, quick,
            )?;
            if json {
                println!("{}", serde_json::to_string_pretty(&r)?);
            } else {
                print!("{}", pfsph_cli::commands::calibrate::render(&r));
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Analyze {
            input,
            invading_phase,
            invading_colour,
            solid_colour,
            pixel_size,
            flow,
            json,
        } => {
            let opts = pfsph_cli::commands::analyze::AnalyzeOptions {
                invading_phase,
                invading_colour,
                solid_colour,
                pixel_size,
                flow,
            };
            let r = pfsph_cli::commands::analyze::analyze_path(&input, &opts)?;
            if json {
                println!("{}", r.to_json()?);
            } else {
                print!("{}", pfsph_cli::commands::analyze::render(&r));
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Baseline {
            model,
            scene,
            seed,
            noise,
            png,
            json,
        } => {
            let loaded = pfsph_io::scene::load(&scene)?;
            let (pattern, r) =
                pfsph_cli::commands::baseline::baseline(&loaded, &model, seed, noise)?;
            if let Some(p) = png {
                pfsph_analysis::raster::write_png(&pattern.grid, &p)?;
            }
            if json {
                println!("{}", r.to_json()?);
            } else {
                println!(
                    "{model} baseline, seed {seed}: breakthrough {}, saturation {:.4}",
                    pattern.breakthrough, pattern.saturation
                );
                print!("{}", pfsph_cli::commands::analyze::render(&r));
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Check { scene, json } => {
            let loaded = pfsph_io::scene::load(&scene)?;
            let info = pfsph_cli::commands::check(&loaded)?;
            if json {
                println!("{}", serde_json::to_string_pretty(&info)?);
            } else {
                print!("{}", pfsph_cli::commands::check::render(&info));
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}
