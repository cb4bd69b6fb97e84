//! `rho3-peers`: the Rust side of `bench/peers.sh`.
//!
//! ```text
//! rho3-peers gen MD.toml N OUT.bin       the pinned pose set (seed rho3_bench::poses::SEED)
//! rho3-peers report DIR [PLOT.png]       RESULT and RATIO lines of DIR/<impl>_<op>.bin, and the plot
//! ```

use std::path::Path;
use std::process::ExitCode;

use rho3_bench::plot::{plot, Curve};
use rho3_bench::poses::{generate, SEED};
use rho3_bench::report::{collect, render};

fn run(args: &[String]) -> Result<(), String> {
    match args {
        [cmd, md, n, out] if cmd == "gen" => {
            let md = rho3_md::load_file(md).map_err(|e| e.to_string())?;
            let n: usize = n.parse().map_err(|_| format!("not a count: {n}"))?;
            let set = generate(&md, n, SEED);
            let tmp = format!("{out}.tmp");
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(&tmp).map_err(|e| format!("{tmp}: {e}"))?,
            );
            set.write_to(&mut f).map_err(|e| format!("{tmp}: {e}"))?;
            drop(f);
            std::fs::rename(&tmp, out).map_err(|e| format!("{out}: {e}"))?;
            println!("rho3-peers: {n} poses (seed {SEED:#x}) -> {out}");
            Ok(())
        }
        [cmd, dir, rest @ ..] if cmd == "report" && rest.len() <= 1 => {
            let all = collect(Path::new(dir)).map_err(|e| e.to_string())?;
            if all.is_empty() {
                return Err(format!("no samples in {dir}"));
            }
            print!("{}", render(&all));
            if let Some(png) = rest.first() {
                let panel = |op: &str| -> Vec<Curve> {
                    all.iter()
                        .filter(|x| x.1 == op)
                        .map(|x| Curve {
                            name: x.0,
                            stats: x.2,
                            ns: x.3.iter().map(|s| s.ns).collect(),
                        })
                        .collect()
                };
                let n = all[0].3.len();
                let caption = format!("Time per call, {n} poses, one run of bench/peers.sh");
                plot(
                    Path::new(png),
                    &caption,
                    &[
                        ("RTRANP35 (inverse)", panel("rtran")),
                        ("VTRANP35 (forward)", panel("vtran")),
                    ],
                )
                .map_err(|e| format!("{png}: {e}"))?;
                println!("\nplot: {png}");
            }
            Ok(())
        }
        _ => {
            Err("usage: rho3-peers gen MD.toml N OUT.bin | rho3-peers report DIR [PLOT.png]".into())
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("rho3-peers: {e}");
            ExitCode::from(2)
        }
    }
}
