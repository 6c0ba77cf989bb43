//! Panics inside an FMI call are caught (`catch_unwind`) and reported through the
//! importer's logger; they must not also print on the host's stderr, which the default
//! panic hook does. A hook installed once (chaining to the previous one) stays silent on
//! threads that are inside an FMI call, and prints as before everywhere else.

use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Once;

thread_local! {
    /// Depth of FMI calls on this thread.
    static INSIDE: Cell<u32> = const { Cell::new(0) };
}

fn install() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if INSIDE.with(|d| d.get()) == 0 {
                previous(info);
            }
        }));
    });
}

/// Runs `f`, catching a panic without printing it.
#[inline]
pub(crate) fn catch<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    install();
    INSIDE.with(|d| d.set(d.get() + 1));
    let r = catch_unwind(AssertUnwindSafe(f));
    INSIDE.with(|d| d.set(d.get().saturating_sub(1)));
    r
}

#[cfg(test)]
mod tests {
    /// The child half of the test below: panics inside [`super::catch`].
    #[test]
    fn panicking_child() {
        if std::env::var_os("DRILLSIM_QUIET_CHILD").is_some() {
            let r = super::catch(|| panic!("a panic inside an FMI call"));
            assert!(r.is_err());
        }
    }

    /// A caught panic prints nothing on stderr (the child process's stderr is read).
    #[test]
    fn a_caught_panic_prints_nothing() {
        let exe = std::env::current_exe().unwrap();
        let out = std::process::Command::new(exe)
            .args([
                "--exact",
                "fmi::quiet::tests::panicking_child",
                "--nocapture",
            ])
            .env("DRILLSIM_QUIET_CHILD", "1")
            .output()
            .unwrap();
        assert!(out.status.success());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert!(String::from_utf8_lossy(&out.stdout).contains("1 passed"));
    }
}
