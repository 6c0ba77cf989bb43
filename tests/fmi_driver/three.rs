//! The FMI 3.0 side of the tests' driver: a logger that keeps every message of an
//! instance, the instantiation the FMI 3.0 tests share, and the check of a refusal.

use drillsim::fmi::fmi3::types::*;
use drillsim::fmi::fmi3::xml as xml3;
use drillsim::fmi::fmi3::*;
use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr, CString};

/// Messages of one FMI 3.0 instance: (status, category, text).
#[derive(Default)]
pub struct Log3(pub RefCell<Vec<(i32, String, String)>>);

impl Log3 {
    pub fn errors(&self) -> Vec<String> {
        let log = self.0.borrow();
        log.iter()
            .filter(|m| m.0 == fmi3Error)
            .map(|m| m.2.clone())
            .collect()
    }
}

pub unsafe extern "C" fn log3(
    env: *mut c_void,
    status: i32,
    category: *const c_char,
    msg: *const c_char,
) {
    let log = &*(env as *const Log3);
    let text = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
    log.0.borrow_mut().push((status, text(category), text(msg)));
}

pub unsafe fn instantiate3(log: &Log3, event_mode: bool, early: bool) -> fmi3Instance {
    let token = CString::new(xml3::instantiation_token()).unwrap();
    let c = fmi3InstantiateCoSimulation(
        c"three".as_ptr(),
        token.as_ptr(),
        std::ptr::null(),
        fmi3False,
        fmi3False,
        event_mode as u8,
        early as u8,
        std::ptr::null(),
        0,
        log as *const Log3 as *mut c_void,
        Some(log3),
        None,
    );
    assert!(!c.is_null(), "{:?}", log.errors());
    c
}

/// Asserts that `status` is fmi3Error and the last error logged holds every one of `words`.
pub fn expect_error(log: &Log3, status: fmi3Status, words: &[&str]) {
    assert_eq!(status, fmi3Error);
    let errors = log.errors();
    let last = errors.last().expect("a message");
    for w in words {
        assert!(last.contains(w), "{w:?} not in {last:?}");
    }
}

/// The serialized bytes of FMU state `s` of instance `c`.
pub unsafe fn serialize3(c: fmi3Instance, s: fmi3FMUState) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(fmi3SerializedFMUStateSize(c, s, &mut size), fmi3OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(
        fmi3SerializeFMUState(c, s, bytes.as_mut_ptr(), size),
        fmi3OK
    );
    bytes
}
