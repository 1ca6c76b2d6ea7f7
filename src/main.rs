//! The `thirdbody` command: parse the command line and dispatch.

fn main() -> std::process::ExitCode {
    thirdbody::app::main()
}
