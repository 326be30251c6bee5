//! `polyaffine render`: a PNG of the requested size, identical bytes on a re-run, and clear
//! errors (exit 2, nothing written) for bad requests.

mod common;
use common::{run, temp_dir};

fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
    let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    (be(16), be(20))
}

#[test]
fn renders_several_meshes_to_a_png_deterministically() {
    let dir = temp_dir("cli_render", "ok");
    let vase = dir.join("vase.obj");
    let net = dir.join("net.off");
    assert!(
        run(&["generate", "revolution", "-o", vase.to_str().unwrap()])
            .status
            .success()
    );
    assert!(
        run(&["generate", "translational", "-o", net.to_str().unwrap()])
            .status
            .success()
    );
    let out = dir.join("both.png");
    let args = [
        "render",
        vase.to_str().unwrap(),
        net.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--size",
        "300x200",
        "--view",
        "20,30",
        "--captions",
        "vase;net",
    ];
    let r = run(&args);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let first = std::fs::read(&out).unwrap();
    assert_eq!(png_size(&first), (300, 200));
    assert!(run(&args).status.success());
    assert_eq!(
        first,
        std::fs::read(&out).unwrap(),
        "same input, same bytes"
    );
    let r = run(&[
        "render",
        vase.to_str().unwrap(),
        "-o",
        dir.join("plain.png").to_str().unwrap(),
        "--color",
        "none",
        "--no-legend",
    ]);
    assert!(r.status.success());
    assert_eq!(
        png_size(&std::fs::read(dir.join("plain.png")).unwrap()),
        (1024, 768)
    );
}

#[test]
fn bad_requests_exit_2_and_write_nothing() {
    let dir = temp_dir("cli_render", "bad");
    let vase = dir.join("vase.obj");
    assert!(
        run(&["generate", "revolution", "-o", vase.to_str().unwrap()])
            .status
            .success()
    );
    let v = vase.to_str().unwrap();
    let out = dir.join("out.png");
    let o = out.to_str().unwrap();
    let (jpg, missing) = (dir.join("x.jpg"), dir.join("missing.obj"));
    let (jpg, missing) = (jpg.to_str().unwrap(), missing.to_str().unwrap());
    let cases: [(&[&str], &str); 6] = [
        (
            &["render", v, "-o", o, "--size", "10000x10000"],
            "megapixels",
        ),
        (&["render", v, "-o", jpg], ".png"),
        (&["render", v, "-o", o, "--captions", "a;b"], "captions"),
        (&["render", v, "-o", o, "--size", "10x10"], "16 to 16384"),
        (&["render", v, "-o", o, "--view", "0,120"], "--view"),
        (&["render", missing, "-o", o], "missing.obj"),
    ];
    for (args, needle) in cases {
        let r = run(args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    assert!(!out.exists() && !dir.join("x.jpg").exists());
    let before = std::fs::read(&vase).unwrap();
    let r = run(&["render", v, "-o", v]);
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(
        before,
        std::fs::read(&vase).unwrap(),
        "the input is untouched"
    );
}

#[test]
fn interpolate_and_explore_draw_their_frames_and_grids() {
    let dir = temp_dir("cli_render", "sequences");
    let (a, b) = (dir.join("a.obj"), dir.join("b.obj"));
    assert!(
        run(&["generate", "translational", "-o", a.to_str().unwrap()])
            .status
            .success()
    );
    let r = run(&[
        "generate",
        "translational",
        "--a",
        "0.6",
        "-o",
        b.to_str().unwrap(),
    ]);
    assert!(r.status.success());
    let strip = dir.join("strip.png");
    let r = run(&[
        "interpolate",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--t",
        "0,0.5,1",
        "-o",
        dir.join("frames").to_str().unwrap(),
        "--render",
        strip.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let (w, h) = png_size(&std::fs::read(&strip).unwrap());
    assert!(w > 2 * h, "three frames side by side: {w}x{h}");

    let grid = dir.join("grid.png");
    let r = run(&[
        "explore",
        a.to_str().unwrap(),
        "--pair",
        "0,1",
        "--grid",
        "3",
        "-o",
        dir.join("grid").to_str().unwrap(),
        "--render",
        grid.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(png_size(&std::fs::read(&grid).unwrap()).0 >= 3 * 200);

    // --render without --grid is refused before any work, and writes nothing.
    let lonely = dir.join("lonely.png");
    let r = run(&[
        "explore",
        a.to_str().unwrap(),
        "-o",
        dir.join("modes").to_str().unwrap(),
        "--render",
        lonely.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert!(!lonely.exists() && !dir.join("modes").exists());
}
