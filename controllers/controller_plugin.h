/* The controller plugin ABI: a depth and pitch controller in a shared
 * library that auvdive loads at run time (controller.type: plugin), usable
 * from C and C++. Version AUVDIVE_CONTROLLER_ABI_VERSION.
 *
 * A plugin exports the four functions below with C linkage. The host
 * (auvdive's closed loop) calls, for each run:
 *
 *   auvdive_controller_abi_version()      once, after loading; must return
 *                                         AUVDIVE_CONTROLLER_ABI_VERSION
 *   auvdive_controller_create(config)     once per run, before the first sample
 *   auvdive_controller_step(self, in, out) once per control period, at t = k period
 *   auvdive_controller_destroy(self)      once, when the run ends (also after a failure)
 *
 * Rules:
 * - Keep every piece of state in the object create returns. No global or
 *   static mutable state: a sweep with --jobs N runs N instances of the
 *   same library at once, one per run, on different threads (each instance
 *   is used by one thread at a time).
 * - Units are SI, angles in radians. Frame: SNAME/NED, depth positive
 *   down, pitch positive nose-up, heave velocity w positive down, pitch rate
 *   q positive nose-up; elevator deflections as the paper's model defines
 *   them (bow, stern).
 * - The host's servos apply the deflection limits and the rate limit (slew)
 *   to any command; the metrics count constraint violations of what was
 *   applied. Respecting the limits is the plugin's job if it wants the
 *   commands it returns to be the ones applied.
 * - step returns 0 and sets out->status = 0 on success. Anything else (or
 *   a command that is NaN or infinite) stops the run with a status naming
 *   out->message; the files written so far stay. A C++ plugin must not let
 *   an exception cross these functions (the host catches it, but C++
 *   exceptions across a C interface are not portable).
 * - Never print to stdout, never call exit.
 * - Forward compatibility: the structs start with `size` (bytes). The host
 *   sets in->size and out->size to the sizes it was built with; a plugin
 *   reads and writes only fields that lie within them (a later version only
 *   appends fields). Use AUVDIVE_CONTROLLER_HAS_FIELD.
 */
#ifndef AUVDIVE_CONTROLLER_PLUGIN_H_
#define AUVDIVE_CONTROLLER_PLUGIN_H_

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define AUVDIVE_CONTROLLER_ABI_VERSION 1

/* Length of auvdive_controller_output.message, with its terminating NUL. */
#define AUVDIVE_CONTROLLER_MESSAGE_SIZE 128

/* What the controller may use at sample k (time t). */
typedef struct auvdive_controller_input {
  size_t size;   /* sizeof(auvdive_controller_input) of the host [bytes] */
  double t;      /* time of sample k [s], t = k * period */
  double period; /* control period Ts [s]; the command is held for one period */
  double depth;  /* measured depth (with sensor noise) [m], down + */
  double pitch;  /* measured pitch (with sensor noise) [rad], nose-up + */
  /* The observer's estimate at k, SNAME: [w heave velocity m/s (down +),
   * q pitch rate rad/s (nose-up +), z depth m (down +), theta pitch rad
   * (nose-up +)]. With observer.type: truth it is the true state. */
  double x_est[4];
  double depth_ref; /* depth reference at t [m], down + */
  double pitch_ref; /* pitch reference at t [rad], nose-up + */
  /* Elevator deflections applied over [k-1, k) [rad]: [bow, stern] (what
   * the servos did with the last command, after limits and slew). */
  double u_applied[2];
  /* The limits of the run (scenario constraints.*). */
  double bow_limit;   /* |bow| <= bow_limit [rad] */
  double stern_limit; /* |stern| <= stern_limit [rad] */
  double rate_limit;  /* |d bow/dt|, |d stern/dt| <= rate_limit [rad/s] */
  double pitch_limit; /* |theta| <= pitch_limit [rad] (no back-off) */
  double depth_min;   /* depth_min <= z [m] */
  double depth_max;   /* z <= depth_max [m] */
} auvdive_controller_input;

/* What the controller decided. The host zeroes it and sets size before
 * each step. */
typedef struct auvdive_controller_output {
  size_t size;     /* sizeof(auvdive_controller_output) of the host [bytes] */
  double u_cmd[2]; /* commanded deflections for [k, k+1) [rad]: [bow, stern] */
  int status;      /* 0 ok; nonzero: failed, the run stops (see message) */
  int iterations;  /* solver iterations this sample (logged as qp_iterations; 0 if none) */
  /* NUL-terminated text the host puts in the run's status when status is
   * nonzero (or step returns nonzero). */
  char message[AUVDIVE_CONTROLLER_MESSAGE_SIZE];
} auvdive_controller_output;

/* True if a struct of the host's size (p->size) holds field `field`. */
#define AUVDIVE_CONTROLLER_HAS_FIELD(p, type, field) \
  ((p)->size >= offsetof(type, field) + sizeof((p)->field))

/* Returns AUVDIVE_CONTROLLER_ABI_VERSION of the header the plugin was
 * built with; the host refuses a library with another version. */
int auvdive_controller_abi_version(void);

/* Creates one controller instance from its configuration, the scenario's
 * controller.plugin.config mapping as JSON text ("{}" if none). Returns
 * NULL on failure after writing a NUL-terminated reason of at most
 * error_size bytes (with the NUL) to error; the host then refuses the
 * scenario (exit 2) and shows the reason. */
void* auvdive_controller_create(const char* config_json, char* error, size_t error_size);

/* One control period: reads in, writes out->u_cmd (and status, iterations,
 * message). Returns 0 on success, nonzero on failure (as out->status). */
int auvdive_controller_step(void* self, const auvdive_controller_input* in,
                            auvdive_controller_output* out);

/* Frees the instance create returned. */
void auvdive_controller_destroy(void* self);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* AUVDIVE_CONTROLLER_PLUGIN_H_ */
