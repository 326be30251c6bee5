//! `--help` of every command and subcommand: every option has a description line, and
//! every generator parameter shows the default it takes when it is not given.

mod common;
use common::run;

fn help(path: &[String]) -> String {
    let mut args = path.to_vec();
    args.push("--help".into());
    let o = run(&args);
    assert!(o.status.success(), "{path:?}");
    String::from_utf8(o.stdout).unwrap()
}

/// Every command path below `path`, with its help text.
fn walk(path: Vec<String>, out: &mut Vec<(Vec<String>, String)>) {
    let text = help(&path);
    if let Some((_, rest)) = text.split_once("Commands:\n") {
        let section = rest.split("\n\n").next().unwrap_or("");
        for line in section.lines() {
            let name = line.split_whitespace().next().unwrap_or("");
            if !name.is_empty() && name != "help" && line.starts_with("  ") {
                let mut p = path.clone();
                p.push(name.to_string());
                walk(p, out);
            }
        }
    }
    out.push((path, text));
}

/// (option, takes a value, its description) for every option line of a help text (clap
/// puts the description on the same line, or on the next, more indented one).
fn options(text: &str) -> Vec<(String, bool, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut found = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let t = line.trim_start();
        if !(line.starts_with("  ") && t.starts_with('-')) {
            continue;
        }
        // "-o, --output <FILE>  text" or "--tol <TOL>  text".
        let (signature, same_line) = match t.split_once("  ") {
            Some((sig, rest)) => (sig.to_string(), rest.trim().to_string()),
            None => (t.to_string(), String::new()),
        };
        let Some(long) = signature.split_whitespace().find(|w| w.starts_with("--")) else {
            continue;
        };
        let description = if same_line.is_empty() {
            lines
                .get(i + 1)
                .map(|l| l.trim())
                .filter(|l| !l.starts_with('-'))
                .unwrap_or("")
                .to_string()
        } else {
            same_line
        };
        found.push((
            long.trim_end_matches(',').to_string(),
            signature.contains('<'),
            description,
        ));
    }
    found
}

fn without_brackets(s: &str) -> String {
    let mut out = String::new();
    let mut depth = 0;
    for c in s.chars() {
        match c {
            '[' => depth += 1,
            ']' => depth -= 1,
            c if depth == 0 => out.push(c),
            _ => {}
        }
    }
    out.trim().to_string()
}

#[test]
fn every_option_has_a_description_and_generators_show_their_defaults() {
    let mut commands = Vec::new();
    walk(Vec::new(), &mut commands);
    assert!(commands.len() > 20, "{}", commands.len());
    let mut checked = 0;
    for (path, text) in &commands {
        for (option, takes_value, description) in options(text) {
            checked += 1;
            assert!(
                !without_brackets(&description).is_empty(),
                "polyaffine {} {option}: no description line",
                path.join(" ")
            );
            let generator = path.first().is_some_and(|c| c == "generate") && path.len() == 2;
            let free = ["--output", "--faces", "--profile"];
            if generator && takes_value && !free.contains(&option.as_str()) {
                // The default is on the option's own help line(s).
                let own = text
                    .lines()
                    .skip_while(|l| !l.contains(&format!("{option} <")))
                    .take(2)
                    .collect::<String>();
                assert!(
                    own.contains("[default: "),
                    "polyaffine {} {option}: no default shown: {own}",
                    path.join(" ")
                );
            }
        }
    }
    assert!(checked > 150, "only {checked} options parsed");
}
