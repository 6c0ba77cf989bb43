//! The adapter core both FMI versions share: the instance behind a C pointer, the guard
//! every exported function runs in (the state's mask, the `logAll` trace, the panic
//! boundary), and the checks of array arguments. Generic over [`Adapter`], which the FMI
//! 2.0 [`super::instance::Instance`] and the FMI 3.0 [`super::fmi3::instance::Instance3`]
//! implement; their statuses are one C `int` with the same values (OK 0 ... Error 3), so
//! one [`FmiResult`] serves both.

use super::instance::FmiResult;
use super::instance_core::InstanceCore;
use super::logger::{Category, Logger};
use super::quiet;
use crate::cosim::{Slave, SlaveError};
use std::ffi::c_void;

/// `OK` and `Error` of both versions' statuses.
const OK: i32 = 0;
const ERROR: i32 = 3;

/// What the shared core needs of an instance of either FMI version, and the checks both
/// versions' functions make through it (written once here).
pub(crate) trait Adapter {
    /// This version's mark of a live instance.
    const MAGIC: u64;
    /// The part of the instance both versions have.
    fn core(&mut self) -> &mut InstanceCore;
    /// The instance's state in its version's state machine: its mask bit and its name.
    fn state(&self) -> (u32, &'static str);
    /// Logs an error in `logStatusError` and returns `Err(Error)`.
    fn fail<T>(&mut self, args: std::fmt::Arguments) -> FmiResult<T>;

    /// The instance's logger.
    #[inline(always)]
    fn logger(&mut self) -> &mut Logger {
        &mut self.core().log
    }

    /// The instance's co-simulation slave.
    #[inline(always)]
    fn slave(&mut self) -> &mut Slave {
        &mut self.core().slave
    }

    /// `Ok` if `func` may be called in the instance's state (its mask `allowed`), else the
    /// refusal, logged.
    #[inline]
    fn check_state(&mut self, func: &str, allowed: u32) -> FmiResult {
        if self.state().0 & allowed != 0 {
            Ok(())
        } else {
            self.wrong_state(func)
        }
    }

    /// The refusal of [`Adapter::check_state`].
    #[cold]
    #[inline(never)]
    fn wrong_state(&mut self, func: &str) -> FmiResult {
        let name = self.state().1;
        self.fail(format_args!("{func}: not allowed in state {name}"))
    }

    /// The slave's result as the adapter's, a refusal logged as `func: why`.
    #[inline]
    fn check<T>(&mut self, func: &str, r: Result<T, SlaveError>) -> FmiResult<T> {
        match r {
            Ok(x) => Ok(x),
            Err(e) => self.refuse(func, e),
        }
    }

    /// Logs a refused slave call as `func: why` and returns `Err(Error)`.
    #[cold]
    #[inline(never)]
    fn refuse<T>(&mut self, func: &str, e: SlaveError) -> FmiResult<T> {
        self.fail(format_args!("{func}: {e}"))
    }
}

/// The instance behind `c`, if `c` is a live instance pointer of this version. Both
/// versions' instances begin with their [`InstanceCore`], which begins with its mark
/// (`repr(C)`): the mark is read alone first, so a pointer to an instance of the other
/// version (a smaller struct, for FMI 2) is refused before its memory is taken for one of
/// this version.
///
/// # Safety
/// `c` must be NULL or a pointer an instantiate function of either version returned, not
/// freed.
#[inline(always)]
pub(crate) unsafe fn instance<'a, I: Adapter>(c: *mut c_void) -> Option<&'a mut I> {
    if c.is_null() || InstanceCore::mark_at(c) != I::MAGIC {
        return None;
    }
    Some(&mut *(c as *mut I))
}

/// Runs `f` on the instance behind `c` if `func` is allowed in its state, tracing the
/// call in `logAll`. Inlined into every exported function (as [`guard_traced`]): a shared
/// out-of-line copy costs a rig's every call its prologue and an indirect call of `f`.
#[inline(always)]
pub(crate) fn guard<I: Adapter>(
    c: *mut c_void,
    func: &'static str,
    allowed: u32,
    f: impl FnOnce(&mut I) -> FmiResult,
) -> i32 {
    let trace = |log: &mut Logger| log.log(OK, Category::All, format_args!("{func}"));
    guard_traced(c, func, allowed, trace, f)
}

/// [`guard`] with the call's own trace line (one per call).
#[inline(always)]
pub(crate) fn guard_traced<I: Adapter>(
    c: *mut c_void,
    func: &'static str,
    allowed: u32,
    trace: impl FnOnce(&mut Logger),
    f: impl FnOnce(&mut I) -> FmiResult,
) -> i32 {
    // SAFETY: the importer passes a pointer from the version's instantiate (or NULL).
    let Some(inst) = (unsafe { instance::<I>(c) }) else {
        return ERROR;
    };
    let r = quiet::catch(|| {
        inst.check_state(func, allowed)?;
        trace(inst.logger());
        f(&mut *inst)
    });
    match r {
        Ok(Ok(())) => OK,
        Ok(Err(status)) => status,
        Err(p) => panicked(inst, func, p),
    }
}

/// After a panic inside `func`: the instance to the error state, the panic logged.
#[cold]
#[inline(never)]
fn panicked<I: Adapter>(inst: &mut I, func: &str, p: Box<dyn std::any::Any + Send>) -> i32 {
    let _ = quiet::catch(|| {
        inst.slave().enter_error_state();
        let _ = inst.fail::<()>(format_args!(
            "{func}: internal error ({}); the instance is now in the error state",
            crate::error::panic_text(p.as_ref())
        ));
    });
    ERROR
}

/// The refusal of a NULL array argument `arg` of `func` with `n` values (kept out of
/// line: the checks of every call stay a compare and a branch).
#[cold]
#[inline(never)]
pub(crate) fn null_argument<I: Adapter, R>(
    inst: &mut I,
    func: &str,
    arg: &str,
    n: usize,
) -> FmiResult<R> {
    inst.fail(format_args!("{func}: {arg} is NULL with {n} values"))
}

/// `p[..n]`, or an error if `p` is NULL and `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` readable values.
pub(crate) unsafe fn slice<'a, I: Adapter, T>(
    inst: &mut I,
    func: &str,
    arg: &str,
    p: *const T,
    n: usize,
) -> FmiResult<&'a [T]> {
    match super::raw_slice(p, n) {
        Some(s) => Ok(s),
        None => null_argument(inst, func, arg, n),
    }
}

/// `p[..n]` for writing, or an error if `p` is NULL and `n > 0`.
///
/// # Safety
/// A non-NULL `p` must point to `n` writable values.
pub(crate) unsafe fn slice_mut<'a, I: Adapter, T>(
    inst: &mut I,
    func: &str,
    arg: &str,
    p: *mut T,
    n: usize,
) -> FmiResult<&'a mut [T]> {
    match super::raw_slice_mut(p, n) {
        Some(s) => Ok(s),
        None => null_argument(inst, func, arg, n),
    }
}
