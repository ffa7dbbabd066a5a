//! `headneck`: the command line of the head-neck-helmet vibration study.

fn main() {
    std::process::exit(headneck::main_with_args(std::env::args_os()));
}
