//! The `deft` program; see [`deft_tasks::cli`].

fn main() -> std::process::ExitCode {
    deft_tasks::cli::main()
}
