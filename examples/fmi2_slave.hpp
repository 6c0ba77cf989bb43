// The pieces the C++ rig controllers share: the logger, the status check, the FMI 2.0
// instance freed on every path out (with typed gets and sets), and strict number and
// flag parsing. Header-only; examples/autodriller.cpp and examples/torque_feedback.cpp
// include it.
#pragma once

#include "drillsim.h"
#include "fmi2Functions.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace rig {

inline void logger(fmi2ComponentEnvironment, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    char text[2048];
    va_list args;
    va_start(args, message);
    std::vsnprintf(text, sizeof text, message, args);
    va_end(args);
    std::fprintf(stderr, "[%s|%s|%d] %s\n", name, category, static_cast<int>(status), text);
}

struct FmiError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

inline void check(fmi2Status s, const char *what) {
    if (s != fmi2OK) throw FmiError(std::string(what) + " returned status " + std::to_string(s));
}

// The instance, freed on every path out.
class Slave {
  public:
    Slave(const char *name, const char *guid, const fmi2CallbackFunctions *cb)
        : c_(fmi2Instantiate(name, fmi2CoSimulation, guid, nullptr, cb, fmi2False, fmi2False)) {
        if (c_ == nullptr) throw FmiError("fmi2Instantiate failed (wrong GUID?)");
    }
    ~Slave() { fmi2FreeInstance(c_); }
    Slave(const Slave &) = delete;
    Slave &operator=(const Slave &) = delete;
    fmi2Component get() const { return c_; }

    void set_real(fmi2ValueReference vr, double x) { check(fmi2SetReal(c_, &vr, 1, &x), "fmi2SetReal"); }
    void set_integer(fmi2ValueReference vr, int x) {
        const fmi2Integer v = x;
        check(fmi2SetInteger(c_, &vr, 1, &v), "fmi2SetInteger");
    }
    void set_boolean(fmi2ValueReference vr, bool x) {
        const fmi2Boolean v = x ? fmi2True : fmi2False;
        check(fmi2SetBoolean(c_, &vr, 1, &v), "fmi2SetBoolean");
    }
    void set_string(fmi2ValueReference vr, const std::string &x) {
        const fmi2String v = x.c_str();
        check(fmi2SetString(c_, &vr, 1, &v), "fmi2SetString");
    }
    double real(fmi2ValueReference vr) const {
        double x = 0.0;
        check(fmi2GetReal(c_, &vr, 1, &x), "fmi2GetReal");
        return x;
    }
    int integer(fmi2ValueReference vr) const {
        fmi2Integer x = 0;
        check(fmi2GetInteger(c_, &vr, 1, &x), "fmi2GetInteger");
        return x;
    }
    bool boolean(fmi2ValueReference vr) const {
        fmi2Boolean x = fmi2False;
        check(fmi2GetBoolean(c_, &vr, 1, &x), "fmi2GetBoolean");
        return x != fmi2False;
    }

  private:
    fmi2Component c_;
};

// A finite number from a flag's value, or exit 2 through `usage` (the program's own).
template <typename Usage>
double number(const char *s, const char *flag, Usage usage) {
    char *end = nullptr;
    double x = std::strtod(s, &end);
    if (end == s || *end != '\0' || !std::isfinite(x)) usage(std::string("bad number for ") + flag + ": " + s);
    return x;
}

// The flags after the GUID: `--dr` alone (on_dr), every other one with its value
// (on_value(flag, value)); a flag without its value exits 2 through `usage`.
template <typename Usage, typename Dr, typename OnValue>
void each_flag(int argc, char **argv, Usage usage, Dr on_dr, OnValue on_value) {
    for (int i = 2; i < argc; i++) {
        const std::string a = argv[i];
        if (a == "--dr") {
            on_dr();
            continue;
        }
        if (i + 1 >= argc) usage("missing value for " + a);
        on_value(a, argv[++i]);
    }
}

}  // namespace rig
