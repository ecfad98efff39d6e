//! From glob patterns to jobs (a vertex/fragment pair, or one file) and from jobs to parsed,
//! written units. Jobs are independent, so they may run on several threads.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::choices::Scene;
use super::EntryPoint;
use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::shaders;
use crate::source::{Source, Stage};
use crate::specialize::{self, Specialization};
use crate::translate::{self, FrontOptions, Output, Parsed, Target};

/// What every job is compiled with.
pub(super) struct Settings<'a> {
    /// `NAME=VALUE` definitions: the build script's, then the variant's (whose forms the
    /// canonical shaders take into their text: [`shaders::with_defines`]).
    pub defines: &'a [(String, String)],
    /// The targets, in the order of the outputs.
    pub targets: &'a [Target],
    /// The specialisation scene, if any.
    pub scene: Option<&'a Scene>,
}

/// What one job reads: a pair lowered together, or one file.
#[derive(Clone, Debug)]
pub(super) enum Job {
    /// A `.vert` and a `.frag` with the same stem in one folder.
    Pair {
        /// The shared path without extension (`shaders/blinn_phong`).
        stem: String,
        /// The vertex stage's source.
        vert: Source,
        /// The fragment stage's source.
        frag: Source,
    },
    /// Any other file, with the entry points listed for it (none: the file's own).
    Single {
        /// The file.
        source: Source,
        /// The entry points to compile one by one.
        entry_points: Vec<(Stage, String)>,
    },
}

impl Job {
    /// The sources the job reads.
    pub(super) fn sources(&self) -> Vec<&Source> {
        match self {
            Job::Pair { vert, frag, .. } => vec![vert, frag],
            Job::Single { source, .. } => vec![source],
        }
    }
}

/// One compiled shader of a job: its parsed module and its outputs, one per target.
#[derive(Debug)]
pub(super) struct Unit {
    /// The name the generated module gives it: `vert`, `frag`, `comp`, an entry point, or
    /// `module` for a WGSL or SPIR-V file compiled whole.
    pub name: String,
    /// The source's name (relative to the manifest).
    pub file: String,
    /// The parsed module with its interface map.
    pub parsed: Parsed,
    /// The outputs, in the order of the targets asked for.
    pub outputs: Vec<Output>,
}

/// The units of one job, with the job's name (`shaders/blinn_phong`, `shaders/a.hlsl`).
#[derive(Debug)]
pub(super) struct JobOutput {
    /// The pair's stem or the single file's name, relative to the manifest.
    pub name: String,
    /// True for a pair (its stages share one uniform layout).
    pub pair: bool,
    /// The scene's constants this job's shaders have (and were specialised with).
    pub fixed: Vec<String>,
    /// Its compiled shaders.
    pub units: Vec<Unit>,
}

pub(super) struct Found {
    pub jobs: Vec<Job>,
    pub watch: Vec<PathBuf>,
    pub errors: Vec<String>,
}

/// Expands the patterns, reads the files, and groups them into jobs.
pub(super) fn find(manifest_dir: &Path, patterns: &[String], entries: &[EntryPoint]) -> Found {
    let mut found = Found {
        jobs: Vec::new(),
        watch: Vec::new(),
        errors: Vec::new(),
    };
    let mut files: Vec<PathBuf> = Vec::new();
    for pattern in patterns {
        if let Some(dir) = literal_dir(pattern) {
            found.watch.push(manifest_dir.join(dir));
        }
        let full = if Path::new(pattern).is_absolute() {
            pattern.clone()
        } else {
            format!(
                "{}/{pattern}",
                glob::Pattern::escape(&manifest_dir.to_string_lossy())
            )
        };
        let paths = match glob::glob(&full) {
            Ok(paths) => paths,
            Err(e) => {
                found.errors.push(format!(
                    "error: invalid glob pattern `{pattern}`: {} at character {}\n",
                    e.msg, e.pos
                ));
                continue;
            }
        };
        let before = files.len();
        for path in paths {
            match path {
                Ok(path) if path.is_file() => files.push(path),
                Ok(_) => {}
                Err(e) => found.errors.push(format!(
                    "{}: error: cannot read: {}\n",
                    relative(manifest_dir, e.path()),
                    e.error()
                )),
            }
        }
        if files.len() == before {
            found
                .errors
                .push(format!("error: the pattern `{pattern}` matches no file\n"));
        }
    }
    files.sort();
    files.dedup();
    let mut sources = Vec::new();
    for path in &files {
        found.watch.push(path.clone());
        let name = relative(manifest_dir, path);
        match std::fs::read(path) {
            Ok(bytes) => sources.push(Source::new(name, bytes)),
            Err(e) => found
                .errors
                .push(format!("{name}: error: cannot read the file: {e}\n")),
        }
    }
    for entry in entries {
        if !sources.iter().any(|s| s.name == entry.file) {
            found.errors.push(format!(
                "{}: error: an entry point (`{}`) is listed for a file no pattern matches\n",
                entry.file, entry.name
            ));
        }
    }
    found.jobs = group(sources, entries);
    found
}

/// The folder a pattern's literal part names (`shaders` for `shaders/*.frag`): watching it
/// makes cargo see a new file. `None` for a pattern without wildcards (the file itself is
/// watched) or one that starts with a wildcard (watching the whole package would rerun the
/// build script for every change in it).
fn literal_dir(pattern: &str) -> Option<String> {
    let parts: Vec<&str> = pattern.split('/').collect();
    let first_wild = parts.iter().position(|p| p.contains(['*', '?', '[']))?;
    (first_wild > 0).then(|| parts[..first_wild].join("/"))
}

fn relative(base: &Path, path: &Path) -> String {
    let path = path.strip_prefix(base).unwrap_or(path);
    path.components()
        .map(|c| c.as_os_str().to_string_lossy())
        .collect::<Vec<_>>()
        .join("/")
}

/// Pairs `.vert` with `.frag` by stem; everything else is a job of its own.
fn group(sources: Vec<Source>, entries: &[EntryPoint]) -> Vec<Job> {
    let stem_of = |s: &Source, ext: &str| s.name.strip_suffix(ext).map(str::to_owned);
    let mut verts: BTreeMap<String, Source> = BTreeMap::new();
    let mut frags: BTreeMap<String, Source> = BTreeMap::new();
    let mut singles = Vec::new();
    for source in sources {
        let listed = entries.iter().any(|e| e.file == source.name);
        match (listed, stem_of(&source, ".vert"), stem_of(&source, ".frag")) {
            (false, Some(stem), _) => {
                verts.insert(stem, source);
            }
            (false, _, Some(stem)) => {
                frags.insert(stem, source);
            }
            _ => singles.push(source),
        }
    }
    let mut jobs = Vec::new();
    for (stem, vert) in verts {
        match frags.remove(&stem) {
            Some(frag) => jobs.push(Job::Pair { stem, vert, frag }),
            None => singles.push(vert),
        }
    }
    singles.extend(frags.into_values());
    singles.sort_by(|a, b| a.name.cmp(&b.name));
    for source in singles {
        let entry_points = entries
            .iter()
            .filter(|e| e.file == source.name)
            .map(|e| (e.stage, e.name.clone()))
            .collect();
        jobs.push(Job::Single {
            source,
            entry_points,
        });
    }
    jobs
}

/// Runs every job, on up to as many threads as there are cores when `parallel`. Each result
/// is the job's units, or its diagnostics rendered against their files.
pub(super) fn run(
    jobs: &[Job],
    settings: &Settings,
    parallel: bool,
) -> Vec<Result<JobOutput, Vec<String>>> {
    let one = |job: &Job| {
        let (job, defines) =
            written(job, settings.defines).map_err(|d| render(job, settings.scene, &d.into()))?;
        run_job(&job, &defines, settings).map_err(|d| render(&job, settings.scene, &d))
    };
    let threads = if parallel {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        1
    };
    if threads <= 1 || jobs.len() <= 1 {
        return jobs.iter().map(one).collect();
    }
    let chunk = jobs.len().div_ceil(threads);
    std::thread::scope(|scope| {
        let handles: Vec<_> = jobs
            .chunks(chunk)
            .map(|chunk| scope.spawn(move || chunk.iter().map(one).collect::<Vec<_>>()))
            .collect();
        handles
            .into_iter()
            .flat_map(|h| {
                // The translator never panics (naga runs under `guard::isolate`); a panic here
                // would be halfway's own bug, so it goes on to the build script.
                h.join().unwrap_or_else(|p| std::panic::resume_unwind(p))
            })
            .collect()
    })
}

/// `job` as a variant's defines write it: the canonical shaders among its files with the forms
/// the defines choose ([`shaders::with_defines`]), and the defines left for the preprocessor
/// (every define, for any other file). Its diagnostics are then about the text written.
fn written(
    job: &Job,
    defines: &[(String, String)],
) -> Result<(Job, Vec<(String, String)>), Diagnostic> {
    Ok(match job {
        Job::Pair { stem, vert, frag } => {
            let (vert, frag, defines) = shaders::pair_with_defines(vert, frag, defines)?;
            let stem = stem.clone();
            (Job::Pair { stem, vert, frag }, defines)
        }
        Job::Single {
            source,
            entry_points,
        } => {
            let (source, defines) = shaders::with_defines(source, defines)?;
            let entry_points = entry_points.clone();
            (
                Job::Single {
                    source,
                    entry_points,
                },
                defines,
            )
        }
    })
}

fn run_job(
    job: &Job,
    defines: &[(String, String)],
    settings: &Settings,
) -> Result<JobOutput, Diagnostics> {
    let base = FrontOptions::new().defines(defines);
    let parsed: Named = match job {
        Job::Pair { vert, frag, .. } => {
            let (v, f) = translate::parse_pair(vert, frag, &base)?;
            vec![("vert".into(), v), ("frag".into(), f)]
        }
        Job::Single {
            source,
            entry_points,
        } if entry_points.is_empty() => {
            let parsed = translate::parse(source, &base).map_err(|d| with_entry_hint(d, source))?;
            let name = match parsed.stage() {
                Some(stage) => stage.extension().to_owned(),
                None => "module".to_owned(),
            };
            vec![(name, parsed)]
        }
        Job::Single {
            source,
            entry_points,
        } => {
            let mut units = Vec::new();
            for (stage, entry) in entry_points {
                let options = base.clone().stage(*stage).entry(entry.clone());
                units.push((entry.clone(), translate::parse(source, &options)?));
            }
            units
        }
    };
    let (parsed, fixed) = match settings.scene {
        Some(scene) => specialized(job, parsed, &scene.spec)?,
        None => (parsed, Vec::new()),
    };
    let mut units = Vec::new();
    for (name, parsed) in parsed {
        let outputs = settings
            .targets
            .iter()
            .map(|t| translate::write(&parsed, *t))
            .collect::<Result<Vec<_>, _>>()?;
        units.push(Unit {
            name,
            file: parsed.file().to_owned(),
            parsed,
            outputs,
        });
    }
    let (name, pair) = match job {
        Job::Pair { stem, .. } => (stem.clone(), true),
        Job::Single { source, .. } => (source.name.clone(), false),
    };
    Ok(JobOutput {
        name,
        pair,
        fixed,
        units,
    })
}

/// A job's parsed modules, each with its name in the generated module.
type Named = Vec<(String, Parsed)>;

/// A job's modules specialised to the scene's constants they have (a scene serves every job
/// of the build, so each takes its own names), with those names.
fn specialized(
    job: &Job,
    parsed: Named,
    spec: &Specialization,
) -> Result<(Named, Vec<String>), Diagnostics> {
    let own = |units: &[&Parsed]| Specialization {
        constants: spec
            .constants
            .iter()
            .filter(|c| units.iter().any(|p| specialize::knows(p, &c.name)))
            .cloned()
            .collect(),
    };
    let all: Vec<&Parsed> = parsed.iter().map(|(_, p)| p).collect();
    let mine = own(&all);
    let fixed: Vec<String> = mine.constants.iter().map(|c| c.name.clone()).collect();
    if fixed.is_empty() {
        // Nothing of the scene is this job's: it stays as written (specialising would still
        // drop unread members, changing the layout for no value the scene gave).
        return Ok((parsed, fixed));
    }
    let out = match (job, &parsed[..]) {
        (Job::Pair { .. }, [(vert_name, v), (frag_name, f)]) => {
            let (v, f) = specialize::specialize_pair(v, f, &mine)?;
            vec![(vert_name.clone(), v), (frag_name.clone(), f)]
        }
        _ => parsed
            .iter()
            .map(|(name, p)| Ok((name.clone(), specialize::specialize(p, &own(&[p]))?)))
            .collect::<Result<_, Diagnostics>>()?,
    };
    Ok((out, fixed))
}

/// The scene's constants that no compiled shader has: a typo must not fix nothing.
pub(super) fn unused_constants(scene: &Scene, jobs: &[JobOutput]) -> Vec<String> {
    let text = scene.source.display_text();
    scene
        .spec
        .constants
        .iter()
        .filter(|c| !jobs.iter().any(|j| j.fixed.contains(&c.name)))
        .map(|c| {
            let d = Diagnostic::error(
                &scene.source.name,
                format!(
                    "`{}` is neither a uniform nor an override of any shader this build compiles",
                    c.name
                ),
            );
            let d = match c.origin.as_ref().and_then(|o| o.span.clone()) {
                Some(span) => d.with_span(span),
                None => d,
            };
            d.render(&text, false)
        })
        .collect()
}

/// The CLI's `--stage`/`--entry` hints mean nothing in a build script: say what to call.
fn with_entry_hint(mut d: Diagnostics, source: &Source) -> Diagnostics {
    let needs_entry = d.0.iter().any(|x| {
        x.message.contains("entry point") || x.message.contains("cannot tell the shader stage")
    });
    if needs_entry {
        if let Some(first) = d.0.first_mut() {
            first.notes.push(format!(
                "in a build script: .entry_point(\"{}\", Stage::Fragment, \"main\") (with the file's stage and entry point)",
                source.name
            ));
        }
    }
    d
}

/// Every diagnostic rendered against the text of the file it is about (a shader of the job,
/// or the scene).
fn render(job: &Job, scene: Option<&Scene>, diagnostics: &Diagnostics) -> Vec<String> {
    let mut sources = job.sources();
    sources.extend(scene.map(|s| &s.source));
    diagnostics
        .0
        .iter()
        .map(|d| {
            let text = sources
                .iter()
                .find(|s| s.name == d.file)
                .map(|s| s.display_text())
                .unwrap_or_default();
            d.render(&text, false)
        })
        .collect()
}
