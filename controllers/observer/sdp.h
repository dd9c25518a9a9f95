// Small linear matrix inequality programs solved with CSDP:
//
//   minimize  c' y   subject to   F0_j + sum_i y_i F_ij  <=  0   (every block j)
//
// where "<= 0" means negative semidefinite. CSDP's dual form is
// min a'y s.t. sum_i y_i A_i - C = Z >= 0, so A_i = -F_i and C = F0.
//
// CSDP calls exit() on malformed input and its easy_sdp() reads a file
// `param.csdp` from the working directory. This wrapper validates every
// program before CSDP sees it (sizes, finiteness, exact symmetry, every
// variable used), builds CSDP's data structures itself and calls the
// lower-level sdp() entry point with its own parameters and printlevel 0,
// so no file is read and nothing is printed. The only libsdp functions it
// calls are initsoln, sort_entries, makefill, sdp and the free routines,
// none of which opens a file.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <utility>
#include <vector>

namespace auvdive {

// One symmetric block F0 + sum_i y_i F_i <= 0 of an LMI program. Only the
// variables that appear in the block are listed in `terms`.
struct LmiBlock {
  Eigen::MatrixXd constant;                            // F0, size x size, symmetric
  std::vector<std::pair<int, Eigen::MatrixXd>> terms;  // (variable index, F_i), symmetric
};

struct LmiProgram {
  int num_variables = 0;
  Eigen::VectorXd objective;  // c, one entry per variable (zero: a feasibility problem)
  std::vector<LmiBlock> blocks;
};

enum class SdpStatus {
  kSolved,        // optimal to CSDP's tolerances
  kInfeasible,    // the LMIs have no solution (CSDP certificate of dual infeasibility)
  kUnbounded,     // the objective is unbounded below (certificate of primal infeasibility)
  kInaccurate,    // CSDP stopped with reduced accuracy or failed; the numbers are not usable
  kInvalidInput,  // rejected before CSDP was called
};
const char* sdp_status_name(SdpStatus s);

// CSDP's tolerances and iteration cap (its documented defaults).
struct SdpSettings {
  double axtol = 1e-8;
  double atytol = 1e-8;
  double objtol = 1e-8;
  int max_iterations = 100;
};

struct SdpSolution {
  SdpStatus status = SdpStatus::kInvalidInput;
  std::string message;  // why, in words, when status is not kSolved
  Eigen::VectorXd y;    // the variables; valid only when status == kSolved
  double objective = 0.0;
  int csdp_code = -1;  // CSDP's return code (-1: not called)
};

// Checks a program; returns "" if CSDP may be called with it, otherwise a
// message naming the first problem found.
std::string validate_lmi_program(const LmiProgram& program);

// Solves the program. Never exits, never prints, never reads files; calls
// into CSDP are serialized by a process-wide mutex (CSDP keeps static state).
SdpSolution solve_lmi_program(const LmiProgram& program, const SdpSettings& settings = {});

}  // namespace auvdive
