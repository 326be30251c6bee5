#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> polyaffine::Result<()> {
    Err(polyaffine::Error::InvalidSetup("not implemented yet".into()))
}
