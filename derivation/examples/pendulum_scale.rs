//! Memory, pool size and a one-shot stage timing of the derivation of the n-link pendulum on a
//! cart (`derivation::systems::pendulum_on_cart`), for the README's scale section:
//!
//! ```text
//! cargo run --release -p derivation --example pendulum_scale -- 1 2 5 10 20 40 60
//! ```
//!
//! For each n it runs the pipeline's stages in order on one pool (check = parse the energies;
//! derive = Lagrange's equations and their split; linearize; CSE of the mass matrix and forcing)
//! and prints, per stage, the wall time of this single run, the pool's node count after it, and
//! the heap's peak and live bytes, counted by a global allocator that wraps the system one. The
//! timings are one run each (the criterion bench `cargo bench -p derivation --bench pendulum`
//! gives the medians); the byte counts are exact and deterministic up to the allocator's
//! requests. It also prints the number of terms of the expanded kinetic energy and residuals,
//! which is where the cost of derive and linearize grows. With `--listing N` it prints the plain-text program of M and F for n = N instead
//! (used to check that two processes produce identical text).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use derivation::{lagrange, linearize, pipeline, systems};

/// The system allocator, counting the bytes live now and the most ever live at once.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded unchanged to `System`; only counters are updated besides.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: same contract as the caller's.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: same contract as the caller's.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            if new_size >= layout.size() {
                let grow = new_size - layout.size();
                let now = LIVE.fetch_add(grow, Ordering::Relaxed) + grow;
                PEAK.fetch_max(now, Ordering::Relaxed);
            } else {
                LIVE.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
            }
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn mib(bytes: usize) -> f64 {
    bytes as f64 / (1024.0 * 1024.0)
}

fn listing(n: usize) -> Result<String, String> {
    let c = systems::pendulum_on_cart(n).map_err(|e| e.to_string())?;
    let mut pool = c.pool;
    let d = pipeline::run(&mut pool, &c.system, &c.declarations.channel_symbols)
        .map_err(|e| e.to_string())?;
    Ok(d.mass_and_forcing.to_plain(&mut pool))
}

fn measure(n: usize) -> Result<(), String> {
    let base = LIVE.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let t = Instant::now();
    let c = systems::pendulum_on_cart(n).map_err(|e| e.to_string())?;
    let mut times = vec![("check", t.elapsed().as_secs_f64())];
    let mut pool = c.pool;
    let mut nodes = vec![pool.len()];
    let mut peaks = vec![PEAK.load(Ordering::Relaxed) - base];

    let t = Instant::now();
    let eq = lagrange::derive(&mut pool, &c.system).map_err(|e| e.to_string())?;
    times.push(("derive+split", t.elapsed().as_secs_f64()));
    nodes.push(pool.len());
    peaks.push(PEAK.load(Ordering::Relaxed) - base);

    let t = Instant::now();
    let lin = linearize::linearize(&mut pool, &eq, &c.declarations.channel_symbols);
    times.push(("linearize", t.elapsed().as_secs_f64()));
    nodes.push(pool.len());
    peaks.push(PEAK.load(Ordering::Relaxed) - base);

    let t = Instant::now();
    let prog = pipeline::mass_and_forcing(&mut pool, &eq);
    times.push(("cse", t.elapsed().as_secs_f64()));
    nodes.push(pool.len());
    peaks.push(PEAK.load(Ordering::Relaxed) - base);
    pool.check().map_err(|e| e.to_string())?;

    // The size of the expanded forms, where the cost of derive and linearize grows: the
    // simplified kinetic energy's terms and the residuals' terms (all equations).
    let kinetic_terms = pool.terms(eq.kinetic).len();
    let residual_terms: usize = eq.residual.iter().map(|&r| pool.terms(r).len()).sum();
    let total: f64 = times.iter().map(|t| t.1).sum();
    let stages: Vec<String> = times
        .iter()
        .zip(&nodes)
        .zip(&peaks)
        .map(|(((s, t), nodes), peak)| {
            format!(
                "{s} {:.2} ms ({nodes} nodes, peak {:.1} MiB)",
                t * 1e3,
                mib(*peak)
            )
        })
        .collect();
    println!(
        "n={n:>2} dof={:>2}: {}; total {:.2} ms; ops {}; temporaries {}; live at end {:.1} MiB; \
         terms: kinetic {kinetic_terms}, residuals {residual_terms}",
        n + 1,
        stages.join(", "),
        total * 1e3,
        prog.op_count(&mut pool),
        prog.temporaries.len(),
        mib(LIVE.load(Ordering::Relaxed) - base),
    );
    drop((lin, eq, prog, pool));
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--listing") {
        let n = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(10);
        match listing(n) {
            Ok(text) => print!("{text}"),
            Err(e) => {
                eprintln!("pendulum n = {n}: {e}");
                std::process::exit(1);
            }
        }
        return;
    }
    let sizes: Vec<usize> = if args.is_empty() {
        vec![1, 2, 5, 10, 20, 40, 60]
    } else {
        match args.iter().map(|a| a.parse()).collect() {
            Ok(v) => v,
            Err(e) => {
                eprintln!("sizes are link counts: {e}");
                std::process::exit(2);
            }
        }
    };
    for n in sizes {
        if let Err(e) = measure(n) {
            eprintln!("pendulum n = {n}: {e}");
            std::process::exit(1);
        }
    }
}
