//! Isolation: glslang in a child process.
//!
//! glslang is C++; an input that makes it abort, overflow its stack or segfault would take the
//! calling process with it, and no Rust code can catch that. With
//! [`Isolation::Worker`](super::Isolation::Worker) each compile runs in a child: the halfway
//! executable run with the hidden argument [`WORKER_ARG`], which calls [`worker_main`]. A child
//! that dies on a signal, exits without an answer, or runs past the timeout (then it is
//! killed) becomes a [`Failure`], which `mod.rs` turns into a located diagnostic.
//!
//! The job and the [`Outcome`] travel as JSON over a Unix socket pair that is the child's
//! stdin: the parent writes the job and shuts its writing half, the child reads it to the end
//! and answers on the same socket. glslang never writes to its stdin, but it does print to
//! stdout (two `#version` lines make it dump its built-in declarations there), so stdout and
//! stderr are only drained and shown when something goes wrong; they are never parsed.

use std::io::{Read, Write};
use std::net::Shutdown;
use std::os::fd::{AsFd, OwnedFd};
use std::os::unix::net::UnixStream;
use std::path::Path;
use std::process::{Command, ExitStatus, Stdio};
use std::time::Duration;

use super::ffi;
use super::job::{Job, Outcome};

/// The hidden command-line argument that makes the halfway binary a glslang worker:
/// `halfway __glslang-worker` reads a job from its stdin (a socket) and answers on it.
pub const WORKER_ARG: &str = "__glslang-worker";

/// How long a worker may run before it is killed. A real shader compiles in milliseconds;
/// only a pathological input (e.g. exponential macro expansion) takes long.
pub const DEFAULT_TIMEOUT: Duration = Duration::from_secs(10);

/// Overrides [`DEFAULT_TIMEOUT`], in milliseconds (for slow machines, and for tests).
pub const TIMEOUT_ENV: &str = "HALFWAY_GLSLANG_TIMEOUT_MS";

/// The worker process's whole job: one [`Job`] from stdin, one [`Outcome`] back on the same
/// socket (see the module's doc). Returns the process exit code. Call it from `main` when the
/// first argument is [`WORKER_ARG`].
pub fn worker_main() -> i32 {
    match answer_channel() {
        Ok(mut channel) => serve(&mut std::io::stdin().lock(), &mut channel),
        Err(error) => {
            eprintln!("halfway {WORKER_ARG}: stdin is not the answer socket: {error}");
            2
        }
    }
}

/// The worker's side of the answer channel: its stdin, which [`run`] makes a Unix socket.
pub fn answer_channel() -> std::io::Result<UnixStream> {
    Ok(UnixStream::from(
        std::io::stdin().as_fd().try_clone_to_owned()?,
    ))
}

/// [`worker_main`] over any streams: reads the job as JSON from `input` to its end, runs it
/// with glslang in this process, writes the outcome as one JSON line. Exit code 0 when an
/// outcome was written (whatever glslang said), 2 for a malformed job.
pub fn serve(input: &mut impl Read, output: &mut impl Write) -> i32 {
    serve_with_stack(input, output, ffi::STACK_BYTES)
}

/// [`serve`] with glslang on a `stack_bytes` stack instead of [`ffi::STACK_BYTES`]: lets a
/// test make a real glslang stack overflow with a small input, to prove the isolation.
#[doc(hidden)]
pub fn serve_with_stack(input: &mut impl Read, output: &mut impl Write, stack_bytes: usize) -> i32 {
    let mut request = String::new();
    if let Err(error) = input.read_to_string(&mut request) {
        eprintln!("halfway {WORKER_ARG}: cannot read the job: {error}");
        return 2;
    }
    let job: Job = match serde_json::from_str(&request) {
        Ok(job) => job,
        Err(error) => {
            eprintln!("halfway {WORKER_ARG}: malformed job: {error}");
            return 2;
        }
    };
    let outcome = ffi::run(&job, stack_bytes);
    let Ok(line) = serde_json::to_string(&outcome) else {
        return 2;
    };
    match writeln!(output, "{line}").and_then(|()| output.flush()) {
        Ok(()) => 0,
        Err(_) => 2,
    }
}

/// Why a worker gave no outcome.
#[derive(Debug)]
pub enum Failure {
    /// The worker could not be started (no such file, not executable, ...).
    Spawn(std::io::Error),
    /// Killed by a signal: glslang crashed (SIGSEGV 11, SIGABRT 6, ...).
    Signal(i32),
    /// Killed after running past the timeout.
    Timeout(Duration),
    /// Exited without a readable answer (`code` is its exit status; `detail` its stderr or
    /// what was wrong with its answer).
    NoAnswer {
        /// The exit status; `None` when a signal ended it.
        code: Option<i32>,
        /// Its stderr, or what was wrong with its answer.
        detail: String,
    },
}

/// The timeout: [`TIMEOUT_ENV`] if set to a number of milliseconds, else [`DEFAULT_TIMEOUT`].
pub fn timeout() -> Duration {
    std::env::var(TIMEOUT_ENV)
        .ok()
        .and_then(|ms| ms.trim().parse::<u64>().ok())
        .map_or(DEFAULT_TIMEOUT, Duration::from_millis)
}

/// Runs `job` in `exe WORKER_ARG`, killing it after `timeout`.
pub fn run(exe: &Path, job: &Job, timeout: Duration) -> Result<Outcome, Failure> {
    let request = serde_json::to_vec(job).map_err(|e| Failure::NoAnswer {
        code: None,
        detail: format!("cannot encode the job: {e}"),
    })?;
    let (ours, theirs) = UnixStream::pair().map_err(Failure::Spawn)?;
    let mut child = Command::new(exe)
        .arg(WORKER_ARG)
        .stdin(OwnedFd::from(theirs))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(Failure::Spawn)?;
    // The child's end of the socket went with the `Command`: the answer reader sees the end
    // of the stream when the child exits. Writing the job, reading the answer, and draining
    // stdout and stderr each run on their own thread: a child that fills one pipe while the
    // parent blocks on another would otherwise deadlock both.
    let mut writing = ours.try_clone().map_err(Failure::Spawn)?;
    let writer = std::thread::spawn(move || {
        // A child that dies early closes the socket: the write error is expected then.
        let _ = writing.write_all(&request);
        let _ = writing.shutdown(Shutdown::Write);
    });
    let read_all = |pipe: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            if let Some(mut pipe) = pipe {
                let _ = pipe.read_to_end(&mut bytes);
            }
            bytes
        })
    };
    // The answer socket reaches its end when the child exits (or closes it): its reader
    // says so on a channel, so the wait below wakes at once instead of polling.
    let (done, finished) = std::sync::mpsc::channel();
    let answer_reader = std::thread::spawn(move || {
        let mut bytes = Vec::new();
        let _ = (&ours).read_to_end(&mut bytes);
        let _ = done.send(());
        bytes
    });
    let out_reader = read_all(
        child
            .stdout
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let err_reader = read_all(
        child
            .stderr
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );

    let status = wait(&mut child, &finished, timeout);
    let _ = writer.join();
    let answer = answer_reader.join().unwrap_or_default();
    let out = out_reader.join().unwrap_or_default();
    let err = err_reader.join().unwrap_or_default();
    let status = status?;
    if let Some(signal) = signal_of(&status) {
        return Err(Failure::Signal(signal));
    }
    let answer = String::from_utf8_lossy(&answer);
    match serde_json::from_str::<Outcome>(answer.trim()) {
        Ok(outcome) if status.success() => Ok(outcome),
        _ => Err(Failure::NoAnswer {
            code: status.code(),
            detail: {
                let printed = format!(
                    "{}{}",
                    String::from_utf8_lossy(&err).trim(),
                    String::from_utf8_lossy(&out).trim()
                );
                if printed.is_empty() {
                    format!("its answer was {:?}", truncate(answer.trim(), 200))
                } else {
                    truncate(&printed, 500).to_owned()
                }
            },
        }),
    }
}

/// Waits for `child`, killing it once `timeout` has passed. `finished` hears from the answer
/// reader when the child's socket closed, which happens as the child exits: the wait wakes
/// then rather than on a polling tick, so a compile of a few milliseconds costs no more. A
/// child that closed the socket but lives on is still held to the timeout.
fn wait(
    child: &mut std::process::Child,
    finished: &std::sync::mpsc::Receiver<()>,
    timeout: Duration,
) -> Result<ExitStatus, Failure> {
    let start = std::time::Instant::now();
    let _ = finished.recv_timeout(timeout);
    let mut pause = Duration::from_micros(50);
    loop {
        match child.try_wait() {
            Ok(Some(status)) => return Ok(status),
            Ok(None) if start.elapsed() >= timeout => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(Failure::Timeout(timeout));
            }
            Ok(None) => {
                std::thread::sleep(pause);
                pause = (pause * 2).min(Duration::from_millis(5));
            }
            Err(error) => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(Failure::Spawn(error));
            }
        }
    }
}

#[cfg(unix)]
fn signal_of(status: &ExitStatus) -> Option<i32> {
    use std::os::unix::process::ExitStatusExt;
    status.signal()
}

#[cfg(not(unix))]
fn signal_of(_: &ExitStatus) -> Option<i32> {
    None
}

fn truncate(text: &str, max: usize) -> &str {
    &text[..crate::diagnostic::floor_char_boundary(text, max)]
}
