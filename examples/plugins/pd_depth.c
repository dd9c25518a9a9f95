/* A depth and pitch controller as an auvdive plugin, in plain C: a PD loop
 * on depth and one on pitch (with an optional depth integral), each asking
 * for an acceleration, allocated to the two elevators through the inverse
 * of the elevators' effect in the paper's model, then held inside the
 * deflection and rate limits:
 *
 *   a_w = depth_kp e_z + depth_ki int(e_z) - depth_kd dz/dt    e_z = z_ref - z
 *   a_q = pitch_kp (theta_ref - theta) - pitch_kd q
 *   dz/dt = w + z_theta theta
 *   [bow, stern] = [b_w_bow b_w_stern; b_q_bow b_q_stern]^-1 [a_w, a_q]
 *
 * Configuration (controller.plugin.config, every key optional; defaults
 * are the built-in PID's gains without the integral, and the paper's
 * DOLPHIN Mk II model at 1.832 m/s):
 *   depth_kp 0.2 [1/s^2]   depth_ki 0 [1/s^3]   depth_kd 0.4 [1/s]
 *   pitch_kp 0.5 [1/s^2]   pitch_kd 1.2 [1/s]   integral_limit 2 [m s]
 *   b_w_bow -0.186  b_w_stern -0.109 [m/s^2 per rad]   heave acceleration
 *   b_q_bow  0.087  b_q_stern -0.092 [rad/s^2 per rad] pitch acceleration
 *   z_theta -1.852 [m/s per rad]   depth rate from pitch (minus the speed)
 *
 * Build (auvdive's CMake builds it as build/examples/plugins/libauvdive_pd.so),
 * against the source tree's header or the installed one:
 *   cc -std=c99 -O2 -Wall -Wextra -shared -fPIC -I controllers \
 *      -o libauvdive_pd.so examples/plugins/pd_depth.c
 *   cc ... -I <prefix>/include/auvdive ...   (installed:
 * <prefix>/include/auvdive/controller_plugin.h)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "controller_plugin.h"

enum {
  kDepthKp,
  kDepthKi,
  kDepthKd,
  kPitchKp,
  kPitchKd,
  kIntegralLimit,
  kBwBow,
  kBwStern,
  kBqBow,
  kBqStern,
  kZTheta,
  kParameters
};
static const char* const kNames[kParameters] = {
    "depth_kp", "depth_ki",  "depth_kd", "pitch_kp",  "pitch_kd", "integral_limit",
    "b_w_bow",  "b_w_stern", "b_q_bow",  "b_q_stern", "z_theta"};
static const double kDefaults[kParameters] = {0.2,    0.0,    0.4,   0.5,    1.2,   2.0,
                                              -0.186, -0.109, 0.087, -0.092, -1.852};

/* Everything of one instance: no global state. */
typedef struct {
  double p[kParameters];
  double alloc[2][2]; /* inverse of [b_w_bow b_w_stern; b_q_bow b_q_stern] */
  double integral;    /* of the depth error [m s] */
} pd_controller;

static void set_error(char* error, size_t size, const char* text, const char* name) {
  if (error && size > 0) snprintf(error, size, text, name);
}

/* Reads the flat JSON object `json` ({"name": number, ...}) into p.
 * Returns 0, or 1 after writing the reason to error. */
static int read_config(const char* json, double* p, char* error, size_t error_size) {
  const char* c = json;
  while ((c = strchr(c, '"')) != NULL) {
    const char* name = c + 1;
    const char* end = strchr(name, '"');
    if (!end) break;
    const size_t len = (size_t)(end - name);
    int i;
    for (i = 0; i < kParameters; ++i) {
      if (strlen(kNames[i]) == len && strncmp(kNames[i], name, len) == 0) break;
    }
    char key[64];
    snprintf(key, sizeof key, "%.*s", (int)(len < 60 ? len : 60), name);
    if (i == kParameters) {
      set_error(error, error_size,
                "unknown key '%s'; expected depth_kp, depth_ki, depth_kd, pitch_kp, pitch_kd, "
                "integral_limit, b_w_bow, b_w_stern, b_q_bow, b_q_stern, z_theta",
                key);
      return 1;
    }
    const char* v = end + 1;
    while (*v == ' ' || *v == ':') ++v;
    char* after = NULL;
    const double x = strtod(v, &after);
    if (after == v || !isfinite(x)) {
      set_error(error, error_size, "%s: expected a number", key);
      return 1;
    }
    p[i] = x;
    c = after;
  }
  return 0;
}

int auvdive_controller_abi_version(void) {
  return AUVDIVE_CONTROLLER_ABI_VERSION;
}

void* auvdive_controller_create(const char* config_json, char* error, size_t error_size) {
  pd_controller* self = (pd_controller*)calloc(1, sizeof *self);
  if (!self) {
    set_error(error, error_size, "%s", "out of memory");
    return NULL;
  }
  memcpy(self->p, kDefaults, sizeof self->p);
  if (read_config(config_json ? config_json : "{}", self->p, error, error_size) != 0) {
    free(self);
    return NULL;
  }
  const double* p = self->p;
  const double det = p[kBwBow] * p[kBqStern] - p[kBwStern] * p[kBqBow];
  if (fabs(det) < 1e-12) {
    set_error(error, error_size, "%s",
              "the elevators cannot set heave and pitch independently (b_w_bow b_q_stern - "
              "b_w_stern b_q_bow is 0)");
    free(self);
    return NULL;
  }
  self->alloc[0][0] = p[kBqStern] / det;
  self->alloc[0][1] = -p[kBwStern] / det;
  self->alloc[1][0] = -p[kBqBow] / det;
  self->alloc[1][1] = p[kBwBow] / det;
  return self;
}

static double clamp(double x, double lo, double hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

int auvdive_controller_step(void* handle, const auvdive_controller_input* in,
                            auvdive_controller_output* out) {
  pd_controller* self = (pd_controller*)handle;
  const double* p = self->p;
  const double w = in->x_est[0], q = in->x_est[1], z = in->x_est[2], theta = in->x_est[3];

  const double e_z = in->depth_ref - z;
  const double z_rate = w + p[kZTheta] * theta;
  const double a_w = p[kDepthKp] * e_z + p[kDepthKi] * self->integral - p[kDepthKd] * z_rate;
  const double a_q = p[kPitchKp] * (in->pitch_ref - theta) - p[kPitchKd] * q;
  const double wanted[2] = {self->alloc[0][0] * a_w + self->alloc[0][1] * a_q,
                            self->alloc[1][0] * a_w + self->alloc[1][1] * a_q};

  /* the deflection and rate limits, from the deflections applied */
  const double limit[2] = {in->bow_limit, in->stern_limit};
  const double max_step = in->rate_limit * in->period;
  int saturated = 0;
  for (int i = 0; i < 2; ++i) {
    const double lo = fmax(-limit[i], in->u_applied[i] - max_step);
    const double hi = fmin(limit[i], in->u_applied[i] + max_step);
    out->u_cmd[i] = clamp(wanted[i], lo, hi);
    saturated |= out->u_cmd[i] != wanted[i];
  }
  /* anti-windup: integrate while the elevators follow the demand, or when
   * the error drives the integral back toward zero */
  if (!saturated || e_z * self->integral < 0.0) {
    self->integral =
        clamp(self->integral + e_z * in->period, -p[kIntegralLimit], p[kIntegralLimit]);
  }
  out->status = 0;
  out->iterations = 0;
  return 0;
}

void auvdive_controller_destroy(void* self) {
  free(self);
}
