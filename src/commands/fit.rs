pub fn run(
    _a: &crate::args::FitArgs,
    _o: &crate::options::Options,
    _out: &mut dyn std::io::Write,
) -> Result<(), crate::error::CliError> {
    Err(crate::error::CliError::Failed("not yet".into()))
}
