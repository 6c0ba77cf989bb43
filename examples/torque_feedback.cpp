// A stick-slip mitigation controller on the drillsim C API: the rig's top-drive speed
// loop with torque feedback (Halsey, Kyllingstad and Kylling 1988, "Torque feedback used
// to cure slip-stick motion", SPE 18049), driving the DrillString model in
// `topdrive.mode = torque` as an FMI 2.0 Co-Simulation slave linked in-process
// (libdrillsim.so, no FMU unpacking). The model's top drive is then a motor of inertia
// `topdrive.inertia` whose torque this program sets at every communication point.
//
// Control law, evaluated at every communication point t_k = k h (h = 0.01 s), from the
// measured top-drive speed w (pipe.speed_top) and pipe torque T (surface.torque):
//   T_lp  <- T_lp + (1 - exp(-h / tau)) (T - T_lp)   the mean torque, low-passed
//   w_set  = r - (T - T_lp) / Z                      torque feedback: the drive gives way
//                                                     to a rising torque, as a damper Z
//                                                     at the pipe's top would
//   e      = w_set - w,  I <- I + e h                 (anti-windup: not integrated while
//                                                     the command is at the limit)
//   T_m    = clamp(kp e + ki I, -T_max, T_max)        motor torque command, N m
// Z = 0 switches the feedback off (a stiff speed loop, the usual drive). Defaults: kp =
// 1e4 N m s/rad, ki = 2e4 N m/rad (the model's stiff defaults), tau = 20 s, Z = 297 N m
// s/rad (the default pipe's torsional impedance sqrt(C_p I_p): with the stiff inner loop
// the drive then looks to the pipe like a matched damper at every frequency), T_max =
// 50 kN m, r = 80 rpm. The explicit
// coupling is stable while h is well below 2 J / kp = 0.2 s (docs/cosimulation.md 6).
//
// Usage:
//   torque_feedback GUID [--stop S] [--rpm RPM] [--z Z] [--kp K] [--ki K] [--tau S]
//                        [--elements N] [--dr] [--every N]
// Prints CSV on stdout, one row every --every communication steps (default 1):
//   time,motor_torque,surface_torque,topdrive_speed,bit_speed,stuck
// (SI units: s, N m, N m, rad/s, rad/s, 0/1), log messages on stderr. Exit status 0 on
// success, 1 on an FMI error, 2 on bad arguments.
//
// Build (scripts/test-all.sh):
//   g++ -std=c++17 -Wall -Wextra -Werror -Iinclude -I<fmpy>/c-code examples/torque_feedback.cpp
//       -Ltarget/release -ldrillsim -Wl,-rpath,$PWD/target/release -o target/torque_feedback
#include "fmi2_slave.hpp"

#include <algorithm>

namespace {

struct Options {
    std::string guid;
    double stop = 300.0, rpm = 80.0, z = 297.0, kp = 1e4, ki = 2e4, tau = 20.0;
    double torque_max = 50e3, step = 0.01;
    int elements = 1;
    bool dr = false;
    long every = 1;
};

[[noreturn]] void usage(const std::string &why) {
    std::fprintf(stderr,
                 "torque_feedback: %s\nusage: torque_feedback GUID [--stop S] [--rpm RPM] [--z Z] "
                 "[--kp K] [--ki K] [--tau S] [--elements N] [--dr] [--every N]\n",
                 why.c_str());
    std::exit(2);
}

Options parse(int argc, char **argv) {
    Options o;
    if (argc < 2) usage("missing GUID");
    o.guid = argv[1];
    rig::each_flag(argc, argv, usage, [&] { o.dr = true; }, [&](const std::string &a, const char *v) {
        const double x = rig::number(v, a.c_str(), usage);
        if (a == "--stop") o.stop = x;
        else if (a == "--rpm") o.rpm = x;
        else if (a == "--z") o.z = x;
        else if (a == "--kp") o.kp = x;
        else if (a == "--ki") o.ki = x;
        else if (a == "--tau") o.tau = x;
        else if (a == "--elements") o.elements = static_cast<int>(x);
        else if (a == "--every") o.every = std::max(1L, static_cast<long>(x));
        else usage("unknown option " + a);
    });
    if (!(o.tau > 0.0) || !(o.stop > 0.0) || !(o.ki > 0.0) || o.z < 0.0)
        usage("--tau, --stop and --ki must be positive, --z not negative");
    return o;
}

int run(const Options &o) {
    const fmi2CallbackFunctions cb = {rig::logger, nullptr, nullptr, nullptr, nullptr};
    rig::Slave s("torque_feedback", o.guid.c_str(), &cb);
    const double r = o.rpm * 3.141592653589793 / 30.0;

    rig::check(fmi2SetupExperiment(s.get(), fmi2False, 0.0, 0.0, fmi2True, o.stop), "fmi2SetupExperiment");
    s.set_boolean(DRILLSIM_VR_REGULATOR_ENABLED, o.dr);
    s.set_integer(DRILLSIM_VR_STRING_ELEMENTS, o.elements);
    s.set_integer(DRILLSIM_VR_TOPDRIVE_MODE, 2);
    s.set_real(DRILLSIM_VR_TOPDRIVE_TORQUE_MAX, o.torque_max);
    rig::check(fmi2EnterInitializationMode(s.get()), "fmi2EnterInitializationMode");
    s.set_real(DRILLSIM_VR_TOPDRIVE_SPEED, r);
    // The stationary start: the motor holds the pipe's torque at the initial speed.
    const double t0 = s.real(DRILLSIM_VR_SURFACE_TORQUE);
    s.set_real(DRILLSIM_VR_TOPDRIVE_TORQUE, t0);
    rig::check(fmi2ExitInitializationMode(s.get()), "fmi2ExitInitializationMode");

    std::printf("time,motor_torque,surface_torque,topdrive_speed,bit_speed,stuck\n");
    const double alpha = 1.0 - std::exp(-o.step / o.tau);
    double mean_torque = t0, integral = t0 / o.ki;
    const long n = std::lround(o.stop / o.step);
    for (long k = 0;; k++) {
        const double t = k * o.step;
        const double w = s.real(DRILLSIM_VR_PIPE_SPEED_TOP);
        const double torque = s.real(DRILLSIM_VR_SURFACE_TORQUE);
        if (k > 0) mean_torque += alpha * (torque - mean_torque);
        const double w_set = o.z > 0.0 ? r - (torque - mean_torque) / o.z : r;
        const double e = w_set - w;
        const double trial = o.kp * e + o.ki * (integral + e * o.step);
        if (std::abs(trial) < o.torque_max) integral += e * o.step;
        const double command = std::clamp(o.kp * e + o.ki * integral, -o.torque_max, o.torque_max);
        if (k % o.every == 0 || k == n) {
            std::printf("%.2f,%.6e,%.6e,%.6e,%.6e,%d\n", t, s.real(DRILLSIM_VR_TOPDRIVE_MOTOR_TORQUE), torque, w,
                        s.real(DRILLSIM_VR_BIT_SPEED), s.boolean(DRILLSIM_VR_BIT_STUCK) ? 1 : 0);
        }
        if (k == n) break;
        s.set_real(DRILLSIM_VR_TOPDRIVE_TORQUE, command);
        rig::check(fmi2DoStep(s.get(), t, (k + 1) * o.step - t, fmi2True), "fmi2DoStep");
    }
    rig::check(fmi2Terminate(s.get()), "fmi2Terminate");
    return 0;
}

}  // namespace

int main(int argc, char **argv) {
    const Options o = parse(argc, argv);
    try {
        return run(o);
    } catch (const rig::FmiError &e) {
        std::fprintf(stderr, "torque_feedback: %s\n", e.what());
        return 1;
    }
}
