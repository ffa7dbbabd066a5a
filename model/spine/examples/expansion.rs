//! One timed run of the cervical spine's macro expansion, as a library call on the model's own
//! source, with the sizes of what it generates: `cargo run --release -p cervical-spine
//! --example expansion`. (The criterion figures are `cargo bench -p cervical-spine`; this is
//! the quick look, one sample.)

use cervical_spine::CervicalSpine;
use derivation::lagrangian;
use model::Model;
use std::time::Instant;

const SOURCE: &str = include_str!("../src/cervical_spine.rs");

fn main() -> Result<(), syn::Error> {
    let start = Instant::now();
    let built = lagrangian::source::build(SOURCE, "CervicalSpine")?;
    let derive = start.elapsed();
    let p = &built.programs;
    let tokens = lagrangian::source::find(SOURCE, "CervicalSpine")?;
    let start = Instant::now();
    let generated = lagrangian::generate(tokens);
    let generate = start.elapsed();
    let text = generated.to_string();
    let equations: usize = [
        <CervicalSpine as Model<24, 3, 6>>::EQUATIONS,
        <CervicalSpine as Model<24, 3, 6>>::EQUATIONS_LATEX,
        <CervicalSpine as Model<24, 3, 6>>::LINEAR_EQUATIONS,
        <CervicalSpine as Model<24, 3, 6>>::LINEAR_EQUATIONS_LATEX,
    ]
    .iter()
    .map(|s| s.len())
    .sum();
    println!("derive (check, Lagrange, split, linearize, CSE): {derive:.2?}");
    println!("whole expansion (derive + emit): {generate:.2?}");
    println!(
        "operations: mass {} | mass + rest {} | energy {} | linearize {} | outputs {} | output linearization {}",
        p.mass.ops, p.mass_and_rest.ops, p.energy.ops, p.linear.ops, p.outputs.ops, p.output_linear.ops
    );
    println!(
        "generated tokens: {} bytes, of which the four equation texts {} bytes and code about {} bytes",
        text.len(),
        equations,
        text.len().saturating_sub(equations)
    );
    Ok(())
}
