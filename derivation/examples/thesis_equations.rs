//! Derives the thesis's 4-DOF head-neck equations (Hayes 1988, Appendix A kinematics and
//! Table 2 energies) and prints them in the layout of Tables 3 and 4, as plain text and LaTeX.
//! The model is the `HeadNeck4` definition of `model/src/models/head_neck4.rs`, the source
//! the `lagrangian!` macro expands, so an edit there changes this output.
use derivation::equation_layout::{linear_table, nonlinear_table, render, Format};
use derivation::lagrangian::source;
use derivation::pipeline;

const HEAD_NECK4: &str = include_str!("../../model/src/models/head_neck4.rs");

fn main() {
    let checked = match source::check(HEAD_NECK4, "HeadNeck4") {
        Ok(c) => c,
        Err(e) => {
            eprintln!("model/src/models/head_neck4.rs: {e}");
            std::process::exit(1);
        }
    };
    let mut pool = checked.pool;
    let start = std::time::Instant::now();
    let d = match pipeline::run(
        &mut pool,
        &checked.system,
        &checked.declarations.channel_symbols,
    ) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("derivation failed: {e}");
            std::process::exit(1);
        }
    };
    let elapsed = start.elapsed();
    let ops = d.mass_and_forcing.op_count(&mut pool);
    let t3 = nonlinear_table(&mut pool, &d.equations);
    let t4 = linear_table(&mut pool, &d.equations, &d.linear);
    println!("# Nonlinear equations of motion (the layout of Table 3)\n");
    println!("{}", render(&mut pool, &t3, Format::Plain));
    println!("# Linearized about q_0 by the Jacobian (the layout of Table 4)\n");
    println!("{}", render(&mut pool, &t4, Format::Plain));
    println!("# LaTeX (Table 3)\n");
    println!("{}", render(&mut pool, &t3, Format::Latex));
    println!(
        "# derive + split + linearize + CSE: {:.2} ms; mass matrix + forcing: {ops} operations",
        elapsed.as_secs_f64() * 1e3
    );
}
