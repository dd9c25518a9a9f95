/* A plugin that fails on purpose, for auvdive's tests of the plugin
 * boundary. It holds the depth reference with a plain PD on the estimate
 * until it is told to fail. Configuration (flat JSON, every key optional):
 *   fail_create  1: create fails with a message naming the key
 *   status_at    t [s]: from that time on, step returns status 7 with a message
 *   nan_at       t [s]: from that time on, step commands NaN (status 0)
 * Built three times (examples/plugins/CMakeLists.txt): as is, with
 * AUVDIVE_TEST_ABI set to another version, and with AUVDIVE_TEST_NO_DESTROY
 * (auvdive_controller_destroy left out). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "controller_plugin.h"

#ifndef AUVDIVE_TEST_ABI
#define AUVDIVE_TEST_ABI AUVDIVE_CONTROLLER_ABI_VERSION
#endif

typedef struct {
  double status_at;
  double nan_at;
} failing_controller;

/* The number after "name": in json, or `otherwise`. */
static double number(const char* json, const char* name, double otherwise) {
  char key[64];
  snprintf(key, sizeof key, "\"%s\"", name);
  const char* at = strstr(json, key);
  if (!at) return otherwise;
  at += strlen(key);
  while (*at == ' ' || *at == ':') ++at;
  char* end = NULL;
  const double v = strtod(at, &end);
  return end == at ? otherwise : v;
}

int auvdive_controller_abi_version(void) {
  return AUVDIVE_TEST_ABI;
}

void* auvdive_controller_create(const char* config_json, char* error, size_t error_size) {
  if (number(config_json, "fail_create", 0) != 0) {
    snprintf(error, error_size, "fail_create is set: refusing to start");
    return NULL;
  }
  failing_controller* self = (failing_controller*)calloc(1, sizeof *self);
  if (!self) return NULL;
  self->status_at = number(config_json, "status_at", INFINITY);
  self->nan_at = number(config_json, "nan_at", INFINITY);
  return self;
}

int auvdive_controller_step(void* handle, const auvdive_controller_input* in,
                            auvdive_controller_output* out) {
  const failing_controller* self = (const failing_controller*)handle;
  if (in->t >= self->status_at - 1e-9) {
    snprintf(out->message, sizeof out->message, "the test plugin fails at t = %g s on purpose",
             self->status_at);
    out->status = 7;
    return 7;
  }
  const double e_z = in->depth_ref - in->x_est[2];
  const double a_w = 0.2 * e_z - 0.4 * (in->x_est[0] - 1.852 * in->x_est[3]);
  const double a_q = 0.5 * (in->pitch_ref - in->x_est[3]) - 1.2 * in->x_est[1];
  const double det = -0.186 * -0.092 - -0.109 * 0.087;
  out->u_cmd[0] = (-0.092 * a_w + 0.109 * a_q) / det;
  out->u_cmd[1] = (-0.087 * a_w - 0.186 * a_q) / det;
  out->iterations = 3; /* reported as qp_iterations */
  if (in->t >= self->nan_at - 1e-9) out->u_cmd[1] = NAN;
  return 0;
}

#ifndef AUVDIVE_TEST_NO_DESTROY
void auvdive_controller_destroy(void* self) {
  free(self);
}
#endif
