/* A rig controller's view of the library: includes the generated drillsim.h together with
 * the FMI standards' fmi2Functions.h and fmi3Functions.h (any FMI 2.0 or FMI 3.0
 * prototype that differs from its standard's is a compile error here), then instantiates, sets parameters, steps a few simulated seconds
 * through the C API, checks statuses and outputs, exercises FMU state and error paths,
 * and frees everything (run under valgrind by scripts/test-all.sh).
 *
 * Build: gcc -std=c11 -Wall -Wextra -Werror -Iinclude -I<fmpy>/c-code tests/c/fmu_c_api.c
 *        -Ltarget/release -ldrillsim -Wl,-rpath,target/release
 * Usage: fmu_c_api <GUID> */
#include "drillsim.h"
#include "fmi2Functions.h"
#include "fmi3Functions.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Every FMI 2.0 Co-Simulation function, by address: a link error if one is missing. */
static void *const all_functions[] = {
    (void *)fmi2GetTypesPlatform, (void *)fmi2GetVersion, (void *)fmi2SetDebugLogging,
    (void *)fmi2Instantiate, (void *)fmi2FreeInstance, (void *)fmi2SetupExperiment,
    (void *)fmi2EnterInitializationMode, (void *)fmi2ExitInitializationMode,
    (void *)fmi2Terminate, (void *)fmi2Reset, (void *)fmi2GetReal, (void *)fmi2GetInteger,
    (void *)fmi2GetBoolean, (void *)fmi2GetString, (void *)fmi2SetReal, (void *)fmi2SetInteger,
    (void *)fmi2SetBoolean, (void *)fmi2SetString, (void *)fmi2GetFMUstate,
    (void *)fmi2SetFMUstate, (void *)fmi2FreeFMUstate, (void *)fmi2SerializedFMUstateSize,
    (void *)fmi2SerializeFMUstate, (void *)fmi2DeSerializeFMUstate,
    (void *)fmi2GetDirectionalDerivative, (void *)fmi2SetRealInputDerivatives,
    (void *)fmi2GetRealOutputDerivatives, (void *)fmi2DoStep, (void *)fmi2CancelStep,
    (void *)fmi2GetStatus, (void *)fmi2GetRealStatus, (void *)fmi2GetIntegerStatus,
    (void *)fmi2GetBooleanStatus, (void *)fmi2GetStringStatus,
};

static int failures = 0;
static int errors_logged = 0;
static char last_message[1024];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message, args);
    va_end(args);
    if (status == fmi2Error) errors_logged++;
    printf("  [%s|%s|%d] %s\n", name, category, (int)status, last_message);
}

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (!(cond)) {                                                     \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
            failures++;                                                    \
        }                                                                  \
    } while (0)

/* Value references from the header's macros (generated from the variable table). */
enum {
    VR_HOOKLOAD = DRILLSIM_VR_HOOKLOAD, VR_TOPDRIVE = DRILLSIM_VR_TOPDRIVE_SPEED,
    VR_REGULATOR = DRILLSIM_VR_REGULATOR_ENABLED, VR_M_A = DRILLSIM_VR_STRING_M_A,
    VR_BLADES = DRILLSIM_VR_BIT_BLADES, VR_FORMATION = DRILLSIM_VR_FORMATION,
    VR_DEPTH = DRILLSIM_VR_BIT_DEPTH, VR_ROP = DRILLSIM_VR_BIT_ROP, VR_SPEED = DRILLSIM_VR_BIT_SPEED,
    VR_WOB = DRILLSIM_VR_BIT_WOB, VR_STUCK = DRILLSIM_VR_BIT_STUCK,
    VR_LAYER = DRILLSIM_VR_FORMATION_LAYER
};

int main(int argc, char **argv) {
    /* The GUID comes from the header; the one the FMU's model description holds (from
     * the command line) must be the same. */
    const char *guid = DRILLSIM_GUID;
    CHECK(argc < 2 || strcmp(argv[1], DRILLSIM_GUID) == 0);
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    size_t n_functions = sizeof all_functions / sizeof all_functions[0];
    for (size_t i = 0; i < n_functions; i++) CHECK(all_functions[i] != NULL);

    CHECK(strcmp(fmi2GetVersion(), "2.0") == 0);
    CHECK(strcmp(fmi2GetTypesPlatform(), fmi2TypesPlatform) == 0);

    /* Wrong GUID and Model Exchange are refused with a message. */
    int before = errors_logged;
    CHECK(fmi2Instantiate("bad", fmi2CoSimulation, "{not-the-guid}", NULL, &cb, fmi2False, fmi2False) == NULL);
    CHECK(fmi2Instantiate("bad", fmi2ModelExchange, guid, NULL, &cb, fmi2False, fmi2False) == NULL);
    CHECK(errors_logged == before + 2);

    fmi2Component c = fmi2Instantiate("rig", fmi2CoSimulation, guid, NULL, &cb, fmi2False, fmi2False);
    CHECK(c != NULL);
    if (c == NULL) return 1;
    const fmi2String categories[2] = {"logEvents", "logStatusError"};
    CHECK(fmi2SetDebugLogging(c, fmi2True, 2, categories) == fmi2OK);
    const fmi2String unknown_category = "logNothing";
    CHECK(fmi2SetDebugLogging(c, fmi2True, 1, &unknown_category) == fmi2Error);

    /* Wrong state: no step before initialization. */
    CHECK(fmi2DoStep(c, 0.0, 0.01, fmi2True) == fmi2Error);

    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 3.0) == fmi2OK);
    const fmi2ValueReference vr_reg = VR_REGULATOR;
    const fmi2Boolean bm = fmi2False;
    CHECK(fmi2SetBoolean(c, &vr_reg, 1, &bm) == fmi2OK);
    const fmi2ValueReference vr_in[2] = {VR_HOOKLOAD, VR_TOPDRIVE};
    const fmi2Real in[2] = {420e3, 80.0 * 3.141592653589793 / 30.0};
    CHECK(fmi2SetReal(c, vr_in, 2, in) == fmi2OK);
    const fmi2ValueReference vr_form = VR_FORMATION;
    const fmi2String formation = "";
    CHECK(fmi2SetString(c, &vr_form, 1, &formation) == fmi2OK);
    const fmi2String bad_formation = "{not json";
    CHECK(fmi2SetString(c, &vr_form, 1, &bad_formation) == fmi2Error);

    CHECK(fmi2EnterInitializationMode(c) == fmi2OK);
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK);

    /* Parameters are fixed now; inputs are not. */
    const fmi2Real mass = 1.0;
    const fmi2ValueReference vr_m = VR_M_A;
    CHECK(fmi2SetReal(c, &vr_m, 1, &mass) == fmi2Error);
    const fmi2Real nan_value = NAN;
    CHECK(fmi2SetReal(c, vr_in, 1, &nan_value) == fmi2Error);
    const fmi2ValueReference unknown = 9999;
    fmi2Real x;
    CHECK(fmi2GetReal(c, &unknown, 1, &x) == fmi2Error);
    CHECK(fmi2GetReal(c, NULL, 1, &x) == fmi2Error);
    CHECK(fmi2GetReal(c, NULL, 0, NULL) == fmi2OK);

    const fmi2ValueReference vr_out[4] = {VR_DEPTH, VR_ROP, VR_SPEED, VR_WOB};
    fmi2Real out[4];
    double t = 0.0, h = 0.01;
    fmi2FMUstate saved = NULL;
    fmi2Real at_save[4] = {0}, after_save[4] = {0};
    for (int k = 1; k <= 300; k++) {
        double next = k * h;
        CHECK(fmi2DoStep(c, t, next - t, fmi2False) == fmi2OK);
        t += next - t;
        if (k == 100) {
            CHECK(fmi2GetFMUstate(c, &saved) == fmi2OK);
            CHECK(fmi2GetReal(c, vr_out, 4, at_save) == fmi2OK);
        }
        if (k == 150) CHECK(fmi2GetReal(c, vr_out, 4, after_save) == fmi2OK);
        if (k % 100 == 0) {
            CHECK(fmi2GetReal(c, vr_out, 4, out) == fmi2OK);
            printf("t = %4.2f s  depth %.6f m  ROP %.3f m/h  bit %.2f rpm  WOB %.1f kN\n", t,
                   out[0], out[1] * 3600.0, out[2] * 30.0 / 3.141592653589793, out[3] * 1e-3);
            CHECK(isfinite(out[0]) && out[1] > 0.0 && out[3] > 0.0);
        }
    }
    fmi2Real now = -1.0;
    CHECK(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &now) == fmi2OK);
    CHECK(now == t);
    fmi2Boolean stuck = -1;
    const fmi2ValueReference vr_stuck = VR_STUCK;
    CHECK(fmi2GetBoolean(c, &vr_stuck, 1, &stuck) == fmi2OK && (stuck == 0 || stuck == 1));
    fmi2Integer layer = -1;
    const fmi2ValueReference vr_layer = VR_LAYER;
    CHECK(fmi2GetInteger(c, &vr_layer, 1, &layer) == fmi2OK && layer == 0);
    fmi2String got = NULL;
    CHECK(fmi2GetString(c, &vr_form, 1, &got) == fmi2OK && got != NULL && got[0] == '\0');

    /* Wrong communication point. */
    CHECK(fmi2DoStep(c, t + 1.0, h, fmi2False) == fmi2Error);

    /* Roll back to t = 1 s, step again: identical outputs. */
    CHECK(fmi2SetFMUstate(c, saved) == fmi2OK);
    t = 1.0;
    for (int k = 101; k <= 150; k++) {
        double next = k * h;
        CHECK(fmi2DoStep(c, t, next - t, fmi2False) == fmi2OK);
        t += next - t;
    }
    CHECK(fmi2GetReal(c, vr_out, 4, out) == fmi2OK);
    CHECK(memcmp(out, after_save, sizeof out) == 0);

    /* Serialize, deserialize, restore: the t = 1 s outputs again. */
    size_t size = 0;
    CHECK(fmi2SerializedFMUstateSize(c, saved, &size) == fmi2OK && size > 0);
    fmi2Byte *bytes = malloc(size);
    CHECK(bytes != NULL);
    CHECK(fmi2SerializeFMUstate(c, saved, bytes, size) == fmi2OK);
    fmi2FMUstate restored = NULL;
    CHECK(fmi2DeSerializeFMUstate(c, bytes, size, &restored) == fmi2OK);
    CHECK(fmi2SetFMUstate(c, restored) == fmi2OK);
    CHECK(fmi2GetReal(c, vr_out, 4, out) == fmi2OK);
    CHECK(memcmp(out, at_save, sizeof out) == 0);
    bytes[3] ^= 0x55; /* corrupt: refused */
    fmi2FMUstate junk = NULL;
    CHECK(fmi2DeSerializeFMUstate(c, bytes, size, &junk) == fmi2Error && junk == NULL);
    free(bytes);
    CHECK(fmi2FreeFMUstate(c, &restored) == fmi2OK && restored == NULL);
    /* `saved` is left for fmi2FreeInstance to free. */

    /* Unsupported functions fail cleanly. */
    CHECK(fmi2CancelStep(c) == fmi2Error);
    CHECK(fmi2GetRealOutputDerivatives(c, vr_out, 1, &layer, out) == fmi2Error);

    CHECK(fmi2Terminate(c) == fmi2OK);
    CHECK(fmi2DoStep(c, t, h, fmi2False) == fmi2Error);
    CHECK(fmi2Reset(c) == fmi2OK);
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK);
    const fmi2Real negative = -5.0;
    CHECK(fmi2SetReal(c, &vr_m, 1, &negative) == fmi2OK);
    CHECK(fmi2ExitInitializationMode(c) == fmi2Error);
    CHECK(strstr(last_message, "string.M_a") != NULL);
    fmi2FreeInstance(c);
    fmi2FreeInstance(NULL);

    if (failures) {
        fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    printf("C API test passed (%zu functions linked)\n", n_functions);
    return 0;
}
