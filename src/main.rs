//! The `drillsim` command line; see [`drillsim::cli`].

fn main() {
    std::process::exit(drillsim::cli::main());
}
