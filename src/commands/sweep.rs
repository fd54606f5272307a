//! `stewart sweep`: one scenario over a grid or a seeded Monte Carlo of
//! varied figures, in parallel on all cores, with a summary table and CSV;
//! `--shard K/N` runs one slice for a batch scheduler, `--merge` joins them.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;

use anyhow::{Context, Result, anyhow, bail};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::args::RerunArgs;
use stewart_app::recording::RecordingOptions;
use stewart_app::runner::{RunHooks, run_scenario};
use stewart_app::scenario::Scenario;
use stewart_app::scenario::vary::{Range, parse_range};

/// Flags of `stewart sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scenario file to vary (ignored with `--merge`).
    pub scenario: Option<PathBuf>,
    /// A varied figure `NAME=FROM..TO:COUNT`: payload_kg, f, radius_mm,
    /// stiffness_factor, noise_v; gamma_r, gamma_k on adaptive-backstepping.
    #[arg(long = "vary", value_name = "NAME=FROM..TO:COUNT")]
    pub vary: Vec<String>,
    /// Draw this many seeded uniform samples in the ranges instead of the grid.
    #[arg(long, value_name = "N")]
    pub monte_carlo: Option<usize>,
    /// Seed of the Monte Carlo draw; each run's own seed is the scenario's
    /// plus its index.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Run only slice K of N (1-based): runs whose index is K−1 modulo N.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Output folder. Default `out/<scenario name>-sweep`.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Join the shard CSVs `FILES…` into `--out`'s `sweep.csv`.
    #[arg(long, value_name = "FILES", num_args = 1..)]
    pub merge: Vec<PathBuf>,
    /// Rerun recording of every run.
    #[command(flatten)]
    pub rerun: RerunArgs,
}

/// Every run's values, in a fixed order: the grid (last figure fastest) or
/// the seeded draw.
fn points(ranges: &[Range], monte_carlo: Option<usize>, seed: u64) -> Vec<Vec<f64>> {
    if let Some(n) = monte_carlo {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        return (0..n)
            .map(|_| {
                ranges
                    .iter()
                    .map(|r| {
                        if r.from == r.to {
                            r.from
                        } else {
                            rng.random_range(r.from.min(r.to)..r.from.max(r.to))
                        }
                    })
                    .collect()
            })
            .collect();
    }
    let mut out = vec![vec![]];
    for r in ranges {
        let values: Vec<f64> = (0..r.count)
            .map(|i| {
                if r.count == 1 {
                    r.from
                } else {
                    r.from + (r.to - r.from) * i as f64 / (r.count - 1) as f64
                }
            })
            .collect();
        out = out
            .into_iter()
            .flat_map(|p| values.iter().map(move |v| [p.clone(), vec![*v]].concat()))
            .collect();
    }
    out
}

fn parse_shard(text: &str) -> Result<(usize, usize)> {
    let err = || anyhow!("--shard {text}: expected K/N with 1 ≤ K ≤ N");
    let (k, n) = text.split_once('/').ok_or_else(err)?;
    let (k, n): (usize, usize) = (k.parse().map_err(|_| err())?, n.parse().map_err(|_| err())?);
    if k == 0 || n == 0 || k > n {
        return Err(err());
    }
    Ok((k, n))
}

/// Runs the command: 0 when every run passes, 1 when any fails.
pub fn run(args: &Args) -> Result<ExitCode> {
    if !args.merge.is_empty() {
        return merge(args);
    }
    let path = args
        .scenario
        .as_ref()
        .ok_or_else(|| anyhow!("stewart sweep needs a scenario file (or --merge)"))?;
    let base = Scenario::load(path)?;
    // The command line's ranges, or else the file's `[sweep]`.
    let (ranges, monte_carlo, seed): (Vec<Range>, _, _) = if args.vary.is_empty() {
        (
            base.sweep
                .vary
                .iter()
                .map(|v| parse_range(v))
                .collect::<Result<_>>()?,
            args.monte_carlo.or(base.sweep.monte_carlo),
            if args.seed == 0 {
                base.sweep.seed
            } else {
                args.seed
            },
        )
    } else {
        (
            args.vary
                .iter()
                .map(|v| parse_range(v))
                .collect::<Result<_>>()?,
            args.monte_carlo,
            args.seed,
        )
    };
    if ranges.is_empty() {
        bail!("stewart sweep needs at least one --vary (or a [sweep] section with vary)");
    }
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
    let recording = args.rerun.options()?;
    // Check every run before running any.
    let runs: Vec<(usize, Vec<f64>, Scenario)> = points(&ranges, monte_carlo, seed)
        .into_iter()
        .enumerate()
        .filter(|(i, _)| shard.is_none_or(|(k, n)| i % n == k - 1))
        .map(|(i, values)| {
            let mut s = base.clone();
            for (r, v) in ranges.iter().zip(&values) {
                s = s.with(&r.name, *v)?;
            }
            s.seed = base.seed + i as u64;
            s.name = format!("{}-{i:04}", base.name);
            Ok((i, values, s))
        })
        .collect::<Result<_>>()?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{}-sweep", base.name)));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let bar = indicatif::ProgressBar::new(runs.len() as u64);
    if !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let stop = AtomicBool::new(false);
    let results: Vec<Result<(usize, Vec<f64>, serde_json::Value)>> = runs
        .par_iter()
        .map(|(i, values, s)| {
            let recording = recording.as_ref().map(|r| RecordingOptions {
                target: r.target.for_run(&s.name),
                rate: r.rate,
            });
            let mut hooks = RunHooks {
                observer: None,
                recording: recording.as_ref(),
            };
            let m = run_scenario(s, &out.join(format!("run-{i:04}")), &stop, &mut hooks)?;
            bar.inc(1);
            Ok((*i, values.clone(), m.json))
        })
        .collect();
    bar.finish_and_clear();
    let mut rows = Vec::new();
    for r in results {
        rows.push(r?);
    }
    rows.sort_by_key(|r| r.0);
    let header = format!(
        "run,{},pass,outcome,worst_rms_leg_error_mm,worst_max_leg_error_mm,real_time_factor",
        ranges
            .iter()
            .map(|r| r.name.as_str())
            .collect::<Vec<_>>()
            .join(",")
    );
    let mut csv = header.clone() + "\n";
    let mut all_pass = true;
    println!("{}", header.replace(',', "  "));
    for (i, values, m) in &rows {
        let worst = |key: &str| {
            m["legs"].as_array().map_or(f64::NAN, |l| {
                l.iter().filter_map(|x| x[key].as_f64()).fold(0.0, f64::max)
            })
        };
        let pass = m["pass"].as_bool() == Some(true);
        all_pass &= pass;
        let line = format!(
            "{i},{},{pass},{},{:.5},{:.5},{:.1}",
            values
                .iter()
                .map(|v| format!("{v}"))
                .collect::<Vec<_>>()
                .join(","),
            m["outcome"].as_str().unwrap_or("?"),
            worst("rms_error_mm"),
            worst("max_error_mm"),
            m["real_time_factor"].as_f64().unwrap_or(0.0)
        );
        println!("{}", line.replace(',', "  "));
        csv += &line;
        csv += "\n";
    }
    let file = match shard {
        Some((k, n)) => format!("sweep-shard-{k}-of-{n}.csv"),
        None => "sweep.csv".to_string(),
    };
    std::fs::write(out.join(&file), csv)
        .with_context(|| format!("writing {}", out.join(&file).display()))?;
    println!(
        "{} runs, {}; table: {}",
        rows.len(),
        if all_pass { "all pass" } else { "some FAIL" },
        out.join(&file).display()
    );
    Ok(if all_pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn merge(args: &Args) -> Result<ExitCode> {
    let mut header: Option<String> = None;
    let mut rows: Vec<(usize, String)> = Vec::new();
    for file in &args.merge {
        let text =
            std::fs::read_to_string(file).with_context(|| format!("reading {}", file.display()))?;
        let mut lines = text.lines();
        let h = lines
            .next()
            .ok_or_else(|| anyhow!("{}: empty", file.display()))?
            .to_string();
        if let Some(first) = &header
            && *first != h
        {
            {
                bail!(
                    "{}: header differs from {}'s",
                    file.display(),
                    args.merge[0].display()
                );
            }
        }
        header = Some(h);
        for line in lines.filter(|l| !l.is_empty()) {
            let index: usize = line
                .split(',')
                .next()
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| anyhow!("{}: bad row `{line}`", file.display()))?;
            rows.push((index, line.to_string()));
        }
    }
    rows.sort_by_key(|r| r.0);
    if rows.windows(2).any(|w| w[0].0 == w[1].0) {
        bail!("--merge: a run appears in two shards");
    }
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from("."));
    std::fs::create_dir_all(&out)?;
    let path: &Path = &out.join("sweep.csv");
    let text = header.unwrap_or_default()
        + "\n"
        + &rows
            .iter()
            .map(|r| r.1.as_str())
            .collect::<Vec<_>>()
            .join("\n")
        + "\n";
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))?;
    println!("merged {} runs into {}", rows.len(), path.display());
    Ok(ExitCode::SUCCESS)
}
