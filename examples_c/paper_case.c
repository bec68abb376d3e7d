/* The paper's case through the native C API: LMA wheels on CHN60 rails (1:40), 73.5 kN per wheel,
 * 300 km/h, the rigid wheelset's z and roll solved for the loads, at lateral shifts -6 ... +6 mm.
 * Prints both wheels' forces (track frame, rail on wheelset) and the patches, then accumulates the
 * wear of 1 s at y = 3 mm (1000 steps of 1 ms) with a profile update after every 20 m.
 * Build: cc -std=c99 -Wall -Wextra -Werror -Iinclude examples_c/paper_case.c \
 *           -Ltarget/release -lwheel_rail_wear -Wl,-rpath,$PWD/target/release -o paper_case */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "wheel_rail_wear.h"

int main(void) {
    WrwConfig cfg;
    WrwState st;
    WrwResult r;
    WrwModel *m;
    WrwWearTotals wear;
    int k, due, updates = 0;

    if (wrw_config_default(&cfg) != 0 || wrw_state_default(&st) != 0) {
        fprintf(stderr, "defaults: %s\n", wrw_last_error());
        return 1;
    }
    cfg.normal_mode = WRW_NORMAL_PRESCRIBED_LOAD;
    m = wrw_model_new(&cfg);
    if (m == NULL) {
        fprintf(stderr, "wrw_model_new: %s\n", wrw_last_error());
        return 1;
    }
    printf("WheelRailWear %s: LMA on CHN60, %.1f kN per wheel, %.0f km/h, %s, %s\n", wrw_version(),
           st.load[0] / 1000.0, st.speed * 3.6,
           cfg.contact_model == WRW_CONTACT_RNHM ? "RNHM" : "other contact model",
           cfg.rigid_slip == WRW_RIGID_SLIP_CURVED ? "curved rigid slip" : "plane rigid slip");
    printf("%7s %10s %10s %10s %10s %10s %10s %3s %3s %6s\n", "y[mm]", "L.Fx[N]", "L.Fy[N]",
           "L.Fz[N]", "R.Fx[N]", "R.Fy[N]", "R.Fz[N]", "nL", "nR", "status");
    for (k = -6; k <= 6; k += 2) {
        st.y = k * 1e-3;
        if (wrw_model_evaluate(m, &st, &r) != 0) {
            fprintf(stderr, "wrw_model_evaluate(y = %d mm): %s\n", k, wrw_last_error());
            wrw_model_free(m);
            return 1;
        }
        printf("%7d %10.1f %10.1f %10.1f %10.1f %10.1f %10.1f %3u %3u %6u\n", k,
               r.wheels[0].force[0], r.wheels[0].force[1], r.wheels[0].force[2],
               r.wheels[1].force[0], r.wheels[1].force[1], r.wheels[1].force[2],
               (unsigned)r.wheels[0].n_patches, (unsigned)r.wheels[1].n_patches,
               (unsigned)r.status);
        if (r.wheels[0].force[2] < 73000.0 || r.wheels[1].force[2] < 73000.0) {
            fprintf(stderr, "unexpected vertical force\n");
            wrw_model_free(m);
            return 1;
        }
    }
    /* wear: the depth per revolution of each evaluation accumulated over the steps, the model put on
       the worn wheels when the configured policy says so */
    wrw_model_free(m);
    cfg.profile_update = WRW_PROFILE_UPDATE_DISTANCE;
    cfg.profile_update_distance = 20.0;
    m = wrw_model_new(&cfg);
    if (m == NULL || wrw_abi_version() != WRW_ABI_VERSION) {
        fprintf(stderr, "wrw_model_new (wear): %s\n", wrw_last_error());
        return 1;
    }
    st.y = 3e-3;
    for (k = 0; k < 1000; ++k) {
        if (wrw_model_evaluate(m, &st, &r) != 0 || (due = wrw_model_wear_step(m, 1e-3, st.speed)) < 0 ||
            (due && wrw_model_profile_update(m) != 0)) {
            fprintf(stderr, "wear step %d: %s\n", k, wrw_last_error());
            wrw_model_free(m);
            return 1;
        }
        updates += due;
    }
    if (wrw_model_wear_totals(m, &wear) != 0 || wear.updates != (uint32_t)updates || updates != 4 ||
        !(wear.max_depth[0] > 0.0)) {
        fprintf(stderr, "wear totals: %s (%d updates)\n", wrw_last_error(), updates);
        wrw_model_free(m);
        return 1;
    }
    printf("wear after %.1f m: %u profile updates, largest depth %.3e m (left) %.3e m (right), worn "
           "mass %.3e kg (left)\n",
           wear.rolled, (unsigned)wear.updates, wear.max_depth[0], wear.max_depth[1],
           wear.worn_mass[0]);
    /* an error is a return code and a message, never a crash */
    st.speed = NAN;
    if (wrw_model_evaluate(m, &st, &r) == 0) {
        fprintf(stderr, "a non-finite speed was accepted\n");
        wrw_model_free(m);
        return 1;
    }
    printf("refused as expected: %s\n", wrw_last_error());
    wrw_model_free(m);
    return 0;
}
