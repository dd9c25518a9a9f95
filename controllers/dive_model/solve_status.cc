#include "controllers/interfaces.h"

namespace auvdive {

const char* solve_status_name(SolveStatus s) {
  switch (s) {
    case SolveStatus::kOptimal:
      return "optimal";
    case SolveStatus::kSoft:
      return "soft";
    case SolveStatus::kApproximate:
      return "approximate";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kFallback:
      return "fallback";
    case SolveStatus::kUnconstrained:
      return "unconstrained";
    case SolveStatus::kExternal:
      return "external";
  }
  return "?";
}

}  // namespace auvdive
