// An autodriller on the drillsim C API: a rig controller that adjusts the hook load to
// hold a target weight on bit, stepping the DrillString model as an FMI 2.0
// Co-Simulation slave linked in-process (libdrillsim.so, no FMU unpacking).
//
// Control law, evaluated at every communication point t_k = k h (h = 0.01 s):
//   W_f   <- W_f + (1 - exp(-h / tau_f)) (W(t_k) - W_f)     measured WOB, low-passed
//   e      = W_target - W_f                                  WOB error, N
//   I     <- I + e h                                         (integral, anti-windup: not
//                                                             integrated while H saturates)
//   H      = clamp(H_0 - kp e - ki I, H_min, H_max)          hook load command, N
// More hook load means less weight on bit, hence the minus signs. Defaults: kp = 0.3,
// ki = 0.4 1/s, tau_f = 1 s (the filter takes out the blade-passing and most of the
// stick-slip ripple of W, which the hook load cannot follow anyway), H_0 = 420 kN (the
// hook load of the initial stationary state), H in [0, 2 MN].
//
// Usage:
//   autodriller GUID [--target N] [--stop S] [--rpm RPM] [--kp K] [--ki K] [--tau S]
//                    [--hookload N] [--formation JSON] [--dr] [--every N]
// GUID: the FMU's GUID, as in modelDescription.xml (e.g. from fmpy's read_model_description).
// Prints CSV on stdout, one row every --every communication steps (default 1):
//   time,hookload,wob,wob_filtered,rop,bit_speed,depth,layer,stuck
// (SI units: s, N, N, N, m/s, rad/s, m, -, 0/1), and log messages on stderr. Exit status
// 0 on success, 1 on an FMI error, 2 on bad arguments.
//
// Build (scripts/test-all.sh):
//   g++ -std=c++17 -Wall -Wextra -Werror -Iinclude -I<fmpy>/c-code examples/autodriller.cpp
//       -Ltarget/release -ldrillsim -Wl,-rpath,$PWD/target/release -o target/autodriller
#include "fmi2_slave.hpp"

#include <algorithm>
#include <vector>

namespace {

using rig::check;
using rig::FmiError;
using rig::logger;

// Value references from modelDescription.xml (stable: crates/core/src/variables/table.rs).
constexpr fmi2ValueReference VR_HOOKLOAD = 0, VR_TOPDRIVE = 1, VR_REGULATOR = 100,
                             VR_FORMATION = 126, VR_DEPTH = 200, VR_ROP = 201,
                             VR_SPEED = 202, VR_WOB = 203, VR_STUCK = 210, VR_LAYER = 214;

struct Options {
    std::string guid;
    double target = 150e3, stop = 60.0, rpm = 80.0, kp = 0.3, ki = 0.4, tau = 1.0;
    double hookload = 420e3, h_min = 0.0, h_max = 2e6, step = 0.01;
    std::string formation;
    bool dr = false;
    long every = 1;
};

[[noreturn]] void usage(const std::string &why) {
    std::fprintf(stderr,
                 "autodriller: %s\nusage: autodriller GUID [--target N] [--stop S] [--rpm RPM] [--kp K] "
                 "[--ki K] [--tau S] [--hookload N] [--formation JSON] [--dr] [--every N]\n",
                 why.c_str());
    std::exit(2);
}

double number(const char *s, const char *flag) { return rig::number(s, flag, usage); }

Options parse(int argc, char **argv) {
    Options o;
    if (argc < 2) usage("missing GUID");
    o.guid = argv[1];
    rig::each_flag(argc, argv, usage, [&] { o.dr = true; }, [&](const std::string &a, const char *v) {
        if (a == "--target") o.target = number(v, "--target");
        else if (a == "--stop") o.stop = number(v, "--stop");
        else if (a == "--rpm") o.rpm = number(v, "--rpm");
        else if (a == "--kp") o.kp = number(v, "--kp");
        else if (a == "--ki") o.ki = number(v, "--ki");
        else if (a == "--tau") o.tau = number(v, "--tau");
        else if (a == "--hookload") o.hookload = number(v, "--hookload");
        else if (a == "--formation") o.formation = v;
        else if (a == "--every") o.every = std::max(1L, static_cast<long>(number(v, "--every")));
        else usage("unknown option " + a);
    });
    if (!(o.tau > 0.0) || !(o.stop > 0.0)) usage("--tau and --stop must be positive");
    return o;
}

int run(const Options &o) {
    const fmi2CallbackFunctions cb = {logger, nullptr, nullptr, nullptr, nullptr};
    rig::Slave s("autodriller", o.guid.c_str(), &cb);
    const double pi = 3.141592653589793;

    check(fmi2SetupExperiment(s.get(), fmi2False, 0.0, 0.0, fmi2True, o.stop), "fmi2SetupExperiment");
    const fmi2ValueReference vr_reg = VR_REGULATOR;
    const fmi2Boolean dr = o.dr ? fmi2True : fmi2False;
    check(fmi2SetBoolean(s.get(), &vr_reg, 1, &dr), "fmi2SetBoolean(regulator.enabled)");
    const fmi2ValueReference vr_form = VR_FORMATION;
    const fmi2String formation = o.formation.c_str();
    check(fmi2SetString(s.get(), &vr_form, 1, &formation), "fmi2SetString(formation)");
    check(fmi2EnterInitializationMode(s.get()), "fmi2EnterInitializationMode");
    s.set_real(VR_HOOKLOAD, o.hookload);
    s.set_real(VR_TOPDRIVE, o.rpm * pi / 30.0);
    check(fmi2ExitInitializationMode(s.get()), "fmi2ExitInitializationMode");

    std::printf("time,hookload,wob,wob_filtered,rop,bit_speed,depth,layer,stuck\n");
    const double alpha = 1.0 - std::exp(-o.step / o.tau);
    double wob_f = s.real(VR_WOB), integral = 0.0, hookload = o.hookload;
    const long n = std::lround(o.stop / o.step);
    for (long k = 0;; k++) {
        const double t = k * o.step;
        const double wob = s.real(VR_WOB);
        if (k > 0) wob_f += alpha * (wob - wob_f);
        const double e = o.target - wob_f;
        double cmd = o.hookload - o.kp * e - o.ki * (integral + e * o.step);
        const bool saturated = cmd < o.h_min || cmd > o.h_max;
        if (!saturated) integral += e * o.step;
        hookload = std::clamp(o.hookload - o.kp * e - o.ki * integral, o.h_min, o.h_max);
        if (k % o.every == 0 || k == n) {
            std::printf("%.2f,%.6e,%.6e,%.6e,%.6e,%.6e,%.9e,%d,%d\n", t, hookload, wob, wob_f,
                        s.real(VR_ROP), s.real(VR_SPEED), s.real(VR_DEPTH), s.integer(VR_LAYER),
                        s.boolean(VR_STUCK) ? 1 : 0);
        }
        if (k == n) break;
        s.set_real(VR_HOOKLOAD, hookload);
        check(fmi2DoStep(s.get(), t, (k + 1) * o.step - t, fmi2True), "fmi2DoStep");
    }
    check(fmi2Terminate(s.get()), "fmi2Terminate");
    return 0;
}

}  // namespace

int main(int argc, char **argv) {
    const Options o = parse(argc, argv);
    try {
        return run(o);
    } catch (const FmiError &e) {
        std::fprintf(stderr, "autodriller: %s\n", e.what());
        return 1;
    }
}
