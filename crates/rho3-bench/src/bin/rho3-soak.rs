//! `rho3-soak [CALLS] [SEED]`: the soak of `rho3_bench::soak` (default 10⁷ calls). Exit 0
//! when the oracle accepted every call, 1 otherwise, 2 on bad arguments.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let parse = |i: usize, d: u64| -> Option<u64> {
        args.get(i).map_or(Some(d), |s| {
            let s = s.replace('_', "");
            s.strip_prefix("0x")
                .map_or_else(|| s.parse().ok(), |h| u64::from_str_radix(h, 16).ok())
        })
    };
    let (Some(calls), Some(seed)) = (parse(0, 10_000_000), parse(1, rho3_bench::soak::SEED)) else {
        eprintln!("usage: rho3-soak [CALLS] [SEED]");
        return ExitCode::from(2);
    };
    println!("rho3-soak: {calls} calls, seed {seed:#x}");
    let rep = rho3_bench::soak::run(calls, seed);
    print!("{}", rep.render());
    if rep.failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
