//! Writes the fitted Phong-to-Blinn exponent's plot (README): `cargo run -p halfway-run --example
//! exponent_plot -- docs/src/pictures/exponent.png`.

fn main() -> std::process::ExitCode {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: exponent_plot OUT.png");
        return std::process::ExitCode::from(2);
    };
    match halfway_run::exponent_plot::png().and_then(|png| {
        std::fs::write(&path, png).map_err(|e| format!("{path}: cannot write: {e}"))
    }) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::from(1)
        }
    }
}
