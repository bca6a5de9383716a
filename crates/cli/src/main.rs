//! The `derail` binary; the command line itself is the library
//! (`src/lib.rs`).

fn main() -> std::process::ExitCode {
    derail_cli::main()
}
