//! `halfway variants`: the choices a variant name combines, and the list `--variants all`
//! benchmarks.

use halfway::variant::{self, Variant};

use crate::input;

#[derive(clap::Args)]
pub struct Args {
    /// Print one variant's defines for the canonical scene instead of the list.
    name: Option<String>,
}

pub fn run(args: Args) -> i32 {
    let mut s = String::new();
    if let Some(name) = args.name {
        let shininess = halfway_run::scene::Material::default().shininess;
        let defines = match Variant::parse(&name)
            .and_then(|v| v.defines(v.exponent(shininess)).map(|d| (v, d)))
        {
            Ok(d) => d,
            Err(e) => {
                eprintln!("error: {e}");
                return 1;
            }
        };
        s += &format!("{}\n", defines.0.name());
        for (k, v) in defines.1 {
            s += &format!("  -D {k}={v}\n");
        }
        for pass in defines.0.passes() {
            s += &format!("  then the pass `{pass}`\n");
        }
        return input::print(&s).err().unwrap_or(0);
    }
    s += "A variant is `canonical` or choices joined by `+`, at most one per axis:\n\n";
    for c in variant::CHOICES {
        s += &format!("  {:<11} {:<15} {}\n", c.name, c.axis, c.about);
    }
    s += "\n`--variants all` (halfway bench) measures:\n\n";
    for name in variant::ALL {
        s += &format!("  {name}\n");
    }
    input::print(&s).err().unwrap_or(0)
}
