//! `cargo xtask stress [--quick] [--only TEXT] [--no-sweeps] [--out DIR] [--jobs N] [--write-doc]`:
//! the stability suite of issue 10.
//!
//! It builds the `pfsph` binary (release), then runs every case of
//! `tests/fixtures/stress/cases.json` (with `--quick`, only the quick tier that `cargo test`
//! runs too) and the time-step-factor sweeps, judges each run (see
//! `crates/pfsph-cli/tests/support/stress.rs`, shared with the test suite), prints a table and
//! writes `<out>/stability_table.md` and `<out>/results.json` (default out:
//! `target/stress`). `--write-doc` also replaces the generated part of `docs/stability.md`.
//!
//! Exit status: non-zero when a case that has no `known_issue` is not acceptable.
//! `PFSPH_STRESS_BIN=<path>` runs that `pfsph` binary instead of building one.

use anyhow::{Context, Result, bail};
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[path = "../../crates/pfsph-cli/tests/support/stress.rs"]
mod cases;

use cases::{Case, Expect, Outcome, Tier};

struct Options {
    quick: bool,
    only: Option<String>,
    sweeps: bool,
    out: Option<PathBuf>,
    jobs: usize,
    write_doc: bool,
}

fn parse(args: &[String]) -> Result<Options> {
    let mut o = Options {
        quick: false,
        only: None,
        sweeps: true,
        out: None,
        jobs: 1,
        write_doc: false,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => o.quick = true,
            "--full" => o.quick = false,
            "--no-sweeps" => o.sweeps = false,
            "--write-doc" => o.write_doc = true,
            "--only" => o.only = Some(it.next().context("--only needs a text")?.clone()),
            "--out" => o.out = Some(PathBuf::from(it.next().context("--out needs a folder")?)),
            "--jobs" => {
                o.jobs = it
                    .next()
                    .context("--jobs needs a number")?
                    .parse()
                    .context("--jobs needs a number")?;
            }
            other => bail!(
                "unknown option `{other}`: cargo xtask stress [--quick] [--only TEXT] [--no-sweeps] [--out DIR] [--jobs N] [--write-doc]"
            ),
        }
    }
    Ok(o)
}

fn build_pfsph(root: &Path) -> Result<PathBuf> {
    // A prebuilt binary (e.g. to stress a release build elsewhere, or while the workspace is
    // being edited): `PFSPH_STRESS_BIN=/path/to/pfsph cargo xtask stress`.
    if let Some(bin) = std::env::var_os("PFSPH_STRESS_BIN") {
        return Ok(PathBuf::from(bin));
    }
    crate::build_pfsph(root)
}

/// A case from the manifest plus its `known_issue`, if any.
struct Planned {
    case: Case,
    known_issue: Option<String>,
}

/// One sweep of the manifest.
struct Sweep {
    term: String,
    key: String,
    default: f64,
    note: String,
    runs: Vec<(f64, Case)>,
}

fn load(fixtures: &Path) -> Result<(Vec<Planned>, Vec<Sweep>)> {
    let all = cases::load_cases(fixtures).map_err(anyhow::Error::msg)?;
    let text = std::fs::read_to_string(fixtures.join("cases.json"))?;
    let doc: Value = serde_json::from_str(&text)?;
    let mut planned = Vec::new();
    for (case, raw) in all
        .into_iter()
        .zip(doc["cases"].as_array().into_iter().flatten())
    {
        planned.push(Planned {
            case,
            known_issue: raw["known_issue"].as_str().map(str::to_string),
        });
    }
    // Sweeps are expanded into synthetic cases through the same loader: build a manifest
    // with one case per multiplier.
    let mut sweeps = Vec::new();
    for s in doc["sweeps"].as_array().into_iter().flatten() {
        let key = s["key"].as_str().context("sweep without key")?.to_string();
        let default = s["default"].as_f64().context("sweep without default")?;
        let term = s["term"].as_str().unwrap_or(&key).to_string();
        let mut synthetic = Vec::new();
        for m in s["multipliers"].as_array().into_iter().flatten() {
            let m = m.as_f64().context("multiplier is not a number")?;
            let mut set = s["set"].as_object().cloned().unwrap_or_default();
            set.insert(key.clone(), json!(default * m));
            let mut c = json!({
                "name": format!("{term} x{m}"),
                "group": "sweep",
                "base": s["base"],
                "tier": "full",
                "set": set,
            });
            if let Some(checks) = s.get("checks") {
                c["checks"] = checks.clone();
                c["replace_checks"] = json!(true);
            }
            synthetic.push(c);
        }
        let manifest =
            json!({"defaults": doc["defaults"], "bases": doc["bases"], "cases": synthetic});
        let expanded =
            cases::parse_cases(&manifest, &format!("sweep {term}")).map_err(anyhow::Error::msg)?;
        let multipliers: Vec<f64> = s["multipliers"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(Value::as_f64)
            .collect();
        sweeps.push(Sweep {
            term,
            key,
            default,
            note: s["note"].as_str().unwrap_or("").to_string(),
            runs: multipliers.into_iter().zip(expanded).collect(),
        });
    }
    Ok((planned, sweeps))
}

fn run_all(
    bin: &Path,
    fixtures: &Path,
    jobs: &[(String, Case)],
    out: &Path,
    parallel: usize,
) -> Result<Vec<Outcome>> {
    let results: std::sync::Mutex<Vec<Option<Result<Outcome, String>>>> =
        std::sync::Mutex::new(vec![None; jobs.len()]);
    let next = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..parallel.max(1) {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some((folder, case)) = jobs.get(k) else {
                        break;
                    };
                    let r = cases::run_case(bin, fixtures, case, &out.join(folder));
                    match &r {
                        Ok(o) => eprintln!(
                            "stress: {:<28} {:<8} {:>7} steps {:>7.1} s  {}",
                            o.name,
                            if o.accepted { "ok" } else { "NOT OK" },
                            o.steps,
                            o.wall,
                            o.verdict
                        ),
                        Err(e) => eprintln!("stress: {:<28} ERROR {e}", case.name),
                    }
                    if let Ok(mut v) = results.lock() {
                        v[k] = Some(r);
                    }
                }
            });
        }
    });
    let v = results
        .into_inner()
        .map_err(|_| anyhow::anyhow!("a worker panicked"))?;
    v.into_iter()
        .zip(jobs)
        .map(|(r, (_, c))| {
            r.unwrap_or_else(|| Err("not run".into()))
                .map_err(|e| anyhow::anyhow!("{}: {e}", c.name))
        })
        .collect()
}

fn fmt_g(x: f64) -> String {
    if !x.is_finite() {
        "–".into()
    } else if x == 0.0 {
        "0".into()
    } else {
        format!("{x:.2e}")
    }
}

fn md_escape(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// Entry point.
pub fn run(args: &[String]) -> Result<()> {
    let opts = parse(args)?;
    let root = crate::root();
    let fixtures = cases::fixtures_dir(&root);
    let out = opts
        .out
        .clone()
        .unwrap_or_else(|| crate::target_dir(&root).join("stress"));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let (planned, sweeps) = load(&fixtures)?;
    let bin = build_pfsph(&root)?;
    let selected: Vec<&Planned> = planned
        .iter()
        .filter(|p| !opts.quick || p.case.tier == Tier::Quick)
        .filter(|p| {
            opts.only
                .as_deref()
                .is_none_or(|t| p.case.name.contains(t) || p.case.group.contains(t))
        })
        .collect();
    eprintln!(
        "stress: {} cases{} with {}",
        selected.len(),
        if opts.sweeps && !opts.quick {
            " and the time-step sweeps"
        } else {
            ""
        },
        bin.display()
    );
    let jobs: Vec<(String, Case)> = selected
        .iter()
        .map(|p| {
            (
                format!("cases/{}", cases::sanitize(&p.case.name)),
                p.case.clone(),
            )
        })
        .collect();
    let outcomes = run_all(&bin, &fixtures, &jobs, &out, opts.jobs)?;

    // Sweeps: run every multiplier (so the table shows the whole curve).
    let mut sweep_results: Vec<(&Sweep, Vec<(f64, Outcome)>)> = Vec::new();
    if opts.sweeps && !opts.quick {
        for s in &sweeps {
            if opts
                .only
                .as_deref()
                .is_some_and(|t| !s.term.contains(t) && t != "sweep")
            {
                continue;
            }
            let jobs: Vec<(String, Case)> = s
                .runs
                .iter()
                .map(|(_, c)| (format!("sweeps/{}", cases::sanitize(&c.name)), c.clone()))
                .collect();
            let o = run_all(&bin, &fixtures, &jobs, &out, opts.jobs)?;
            sweep_results.push((s, s.runs.iter().map(|r| r.0).zip(o).collect()));
        }
    }

    // Tables.
    let mut md = String::new();
    let _ = writeln!(
        md,
        "| group | case | result | steps | Δt set by | max \\|n/n₀−1\\| | max KE (J/m) | checks | wall (s) |"
    );
    let _ = writeln!(md, "|---|---|---|---:|---|---:|---:|---|---:|");
    let mut bad = Vec::new();
    let mut known = Vec::new();
    for (p, o) in selected.iter().zip(&outcomes) {
        let mark = if o.accepted {
            match (o.status == "completed", p.known_issue.is_some()) {
                (true, false) => "stable",
                (true, true) => "stable (known issue)",
                (false, false) => "stopped cleanly",
                (false, true) => "stopped cleanly (**known issue**)",
            }
        } else if p.known_issue.is_some() {
            "**KNOWN ISSUE**"
        } else {
            "**FAIL**"
        };
        let checks = if o.status == "completed" {
            o.checks
                .iter()
                .map(|(w, ok)| format!("{}{}", if *ok { "" } else { "✗ " }, w))
                .collect::<Vec<_>>()
                .join("; ")
        } else {
            o.verdict.clone()
        };
        let checks = match &p.known_issue {
            Some(k) => format!("{checks}. **Known issue:** {k}"),
            None => checks,
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {:.1} |",
            p.case.group,
            md_escape(&p.case.name),
            mark,
            o.steps,
            o.binding,
            fmt_g(o.max_density_deviation),
            fmt_g(o.ke_max),
            md_escape(&checks),
            o.wall
        );
        if let (true, Some(k)) = (o.accepted, &p.known_issue) {
            known.push(format!("{}: {} ({})", p.case.name, o.verdict, k));
        } else if !o.accepted {
            match &p.known_issue {
                Some(k) => known.push(format!("{}: {} ({})", p.case.name, o.verdict, k)),
                None => bad.push(format!("{}: {}", p.case.name, o.verdict)),
            }
        }
        let _ = p.case.expect == Expect::Stable;
    }
    let mut sweep_md = String::new();
    if !sweep_results.is_empty() {
        let _ = writeln!(
            sweep_md,
            "| term | scene | factor (× default) | result | Δt set by | max \\|n/n₀−1\\| | max KE (J/m) | steps |"
        );
        let _ = writeln!(sweep_md, "|---|---|---|---|---|---:|---:|---:|");
        let mut summary_md = String::new();
        let _ = writeln!(
            summary_md,
            "| term | default | largest stable factor while the term sets Δt | first unstable | scene |"
        );
        let _ = writeln!(summary_md, "|---|---:|---|---|---|");
        for (s, runs) in &sweep_results {
            let mut largest: Option<f64> = None;
            let mut first_bad: Option<(f64, String)> = None;
            let mut handed_over: Option<(f64, String)> = None;
            for (m, o) in runs {
                let binds = o.binding == term_word(&s.term);
                let _ = writeln!(
                    sweep_md,
                    "| {} | {} | {} (×{m}) | {} | {} | {} | {} | {} |",
                    s.term,
                    md_escape(&s.note),
                    fmt_factor(s.default * m),
                    if o.accepted {
                        "stable".to_string()
                    } else {
                        md_escape(&o.verdict)
                    },
                    o.binding,
                    fmt_g(o.max_density_deviation),
                    fmt_g(o.ke_max),
                    o.steps
                );
                if first_bad.is_some() {
                    continue;
                }
                if o.accepted {
                    if binds {
                        largest = Some(*m);
                    } else if handed_over.is_none() && largest.is_some() {
                        handed_over = Some((*m, o.binding.clone()));
                    }
                } else {
                    first_bad = Some((*m, o.verdict.clone()));
                }
            }
            let largest_txt = match (largest, &handed_over) {
                (Some(m), Some((h, by))) => format!(
                    "≥ {} (×{m}); from ×{h} the {by} limit sets Δt",
                    fmt_factor(s.default * m)
                ),
                (Some(m), None) => format!("{} (×{m})", fmt_factor(s.default * m)),
                (None, _) => "none".to_string(),
            };
            let bad_txt = first_bad
                .as_ref()
                .map_or("none in the sweep".to_string(), |(m, v)| {
                    format!("{} (×{m}): {}", fmt_factor(s.default * m), md_escape(v))
                });
            let _ = writeln!(
                summary_md,
                "| {} | {} | {} | {} | {} |",
                s.term,
                fmt_factor(s.default),
                largest_txt,
                bad_txt,
                md_escape(&s.note)
            );
        }
        sweep_md = format!("{summary_md}\n{sweep_md}");
    }
    let mut doc = String::new();
    let _ = writeln!(
        doc,
        "Generated by `cargo xtask stress{}` ({} cases).\n",
        if opts.quick { " --quick" } else { "" },
        selected.len()
    );
    doc.push_str(&md);
    if !sweep_md.is_empty() {
        doc.push_str("\n### Time-step factor sweeps\n\n");
        doc.push_str(&sweep_md);
    }
    std::fs::write(out.join("stability_table.md"), &doc)?;
    let results: Vec<Value> = selected
        .iter()
        .zip(&outcomes)
        .map(|(p, o)| outcome_json(&p.case, o))
        .chain(sweep_results.iter().flat_map(|(s, runs)| {
            runs.iter().map(move |(m, o)| {
                let mut v = outcome_json(&s.runs[0].1, o);
                v["sweep"] = json!({"term": s.term, "key": s.key, "multiplier": m});
                v
            })
        }))
        .collect();
    std::fs::write(
        out.join("results.json"),
        serde_json::to_string_pretty(&results)?,
    )?;
    println!("{doc}");
    if opts.write_doc {
        write_doc(&root.join("docs").join("stability.md"), &doc)?;
    }
    for k in &known {
        eprintln!("stress: known issue: {k}");
    }
    if !bad.is_empty() {
        bail!(
            "{} case(s) not acceptable:\n  {}",
            bad.len(),
            bad.join("\n  ")
        );
    }
    eprintln!("stress: results in {}", out.display());
    Ok(())
}

/// The binding-limit word that a sweep's term name starts with.
fn term_word(term: &str) -> &str {
    term.split_whitespace().next().unwrap_or(term)
}

fn fmt_factor(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

fn outcome_json(case: &Case, o: &Outcome) -> Value {
    json!({
        "name": o.name,
        "group": case.group,
        "exit": o.exit,
        "status": o.status,
        "accepted": o.accepted,
        "verdict": o.verdict,
        "error": o.error,
        "steps": o.steps,
        "binding": o.binding,
        "max_density_deviation": o.max_density_deviation,
        "mass_drift": o.mass_drift,
        "ke_max": o.ke_max,
        "wall_seconds": o.wall,
        "checks": o.checks.iter().map(|(w, ok)| json!({"check": w, "passed": ok})).collect::<Vec<_>>(),
    })
}

/// Replaces the text between `<!-- stress:begin -->` and `<!-- stress:end -->`.
fn write_doc(path: &Path, generated: &str) -> Result<()> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let (begin, end) = ("<!-- stress:begin -->", "<!-- stress:end -->");
    let (Some(a), Some(b)) = (text.find(begin), text.find(end)) else {
        bail!("{} has no {begin} … {end} markers", path.display());
    };
    let new = format!("{}{begin}\n{generated}\n{}", &text[..a], &text[b..]);
    std::fs::write(path, new)?;
    Ok(())
}
