//! The FMI 2.0 Co-Simulation C API (to come): the only place with `unsafe` and `extern "C"`.
