//! Writes a picture of a mesh file for a quick look: `cargo run --example look -- MESH OUT.png`.
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mesh = polyaffine::io::read_mesh(std::path::Path::new(&args[1]))
        .unwrap()
        .mesh;
    let panels = [polyaffine_render::Panel::new(&mesh, args[1].as_str())];
    let opts = polyaffine_render::RenderOptions::default();
    let t = std::time::Instant::now();
    let pic = polyaffine_render::render(&panels, &opts).unwrap();
    eprintln!("{:.1} ms", t.elapsed().as_secs_f64() * 1e3);
    pic.write_png(std::path::Path::new(&args[2])).unwrap();
}
