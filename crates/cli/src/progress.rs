//! Progress bars on stderr, shown only when stderr is a terminal (a script
//! or a test reading stderr sees nothing of them).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;

/// A bar over `len` units named `unit` ("cases", "steps").
pub fn bar(len: f64, unit: &str) -> ProgressBar {
    let bar = ProgressBar::new(len.max(0.0) as u64);
    if std::io::stderr().is_terminal() {
        let template =
            format!("{{bar:40}} {{pos}}/{{len}} {unit}, {{elapsed}} elapsed, ETA {{eta}} {{msg}}");
        if let Ok(style) = ProgressStyle::with_template(&template) {
            bar.set_style(style);
        }
    } else {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    bar
}
