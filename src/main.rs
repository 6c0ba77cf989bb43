//! The `drillsim` command line; see [`drillsim_cli::cli`].

fn main() {
    std::process::exit(drillsim_cli::cli::main());
}
