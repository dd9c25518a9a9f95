#include "controllers/observer/sdp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <vector>

extern "C" {
#include <declarations.h>
}

namespace auvdive {
namespace {

// Largest block and variable count accepted (far above what the observers
// need; it keeps a bad caller from asking CSDP for gigabytes).
constexpr int kMaxTotalSize = 2000;
constexpr int kMaxVariables = 5000;

bool is_symmetric(const Eigen::MatrixXd& m) {
  const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
  return ((m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-10 * scale);
}

// Frees a list of CSDP's sparse blocks.
void free_sparse_blocks(sparseblock* p) {
  while (p != nullptr) {
    sparseblock* next = p->next;
    std::free(p->entries);
    std::free(p->iindices);
    std::free(p->jindices);
    std::free(p);
    p = next;
  }
}

// Every pointer CSDP needs, freed in one place whatever happens.
struct CsdpProblem {
  int n = 0;
  int k = 0;
  blockmatrix C{0, nullptr};
  double* a = nullptr;
  constraintmatrix* constraints = nullptr;
  blockmatrix X{0, nullptr}, Z{0, nullptr};
  double* y = nullptr;

  ~CsdpProblem() {
    if (constraints != nullptr) {
      for (int i = 1; i <= k; ++i) free_sparse_blocks(constraints[i].blocks);
      std::free(constraints);
    }
    if (X.blocks != nullptr) free_mat(X);
    if (Z.blocks != nullptr) free_mat(Z);
    std::free(y);
    if (C.blocks != nullptr) free_mat(C);
    std::free(a);
  }
};

// The work arrays sdp() takes (the same set easy_sdp() allocates).
struct CsdpWorkspace {
  blockmatrix work1{0, nullptr}, work2{0, nullptr}, work3{0, nullptr};
  blockmatrix bestx{0, nullptr}, bestz{0, nullptr}, cholxinv{0, nullptr}, cholzinv{0, nullptr};
  blockmatrix Zi{0, nullptr}, dZ{0, nullptr}, dX{0, nullptr};
  std::vector<double*> vectors;  // every plain double array, freed together
  double *workvec[8] = {}, *diagO = nullptr, *besty = nullptr, *rhs = nullptr, *dy = nullptr,
         *dy1 = nullptr, *Fp = nullptr, *O = nullptr;
  sparseblock** byblocks = nullptr;
  constraintmatrix fill{nullptr};

  double* vec(std::size_t count) {
    double* p = static_cast<double*>(std::calloc(count, sizeof(double)));
    vectors.push_back(p);
    return p;
  }
  bool allocated() const {
    for (double* p : vectors) {
      if (p == nullptr) return false;
    }
    return byblocks != nullptr;
  }
  // the blocks stored in full, and the packed ones
  std::array<blockmatrix*, 6> full() { return {&work1, &work2, &work3, &Zi, &dZ, &dX}; }
  std::array<blockmatrix*, 4> packed() { return {&bestx, &bestz, &cholxinv, &cholzinv}; }
  ~CsdpWorkspace() {
    for (blockmatrix* m : full()) {
      if (m->blocks != nullptr) free_mat(*m);
    }
    for (blockmatrix* m : packed()) {
      if (m->blocks != nullptr) free_mat_packed(*m);
    }
    for (double* p : vectors) std::free(p);
    std::free(byblocks);
    free_sparse_blocks(fill.blocks);
  }
};

// The meanings of sdp()'s return codes 0..10.
const char* csdp_code_meaning(int code) {
  static const char* const kMeanings[] = {
      "solved",
      "primal infeasible (the objective is unbounded below)",
      "dual infeasible (the LMIs have no solution)",
      "solved only to reduced accuracy",
      "maximum iterations reached",
      "stuck at the edge of primal feasibility",
      "stuck at the edge of dual feasibility",
      "lack of progress",
      "X, Z or O was singular",
      "NaN or Inf values detected",
      "stopped by a signal",
  };
  return code >= 0 && code <= 10 ? kMeanings[code] : "unknown return code";
}

std::mutex& csdp_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

const char* sdp_status_name(SdpStatus s) {
  switch (s) {
    case SdpStatus::kSolved:
      return "solved";
    case SdpStatus::kInfeasible:
      return "infeasible";
    case SdpStatus::kUnbounded:
      return "unbounded";
    case SdpStatus::kInaccurate:
      return "inaccurate";
    case SdpStatus::kInvalidInput:
      return "invalid-input";
  }
  return "?";
}

std::string validate_lmi_program(const LmiProgram& p) {
  using std::to_string;
  if (p.num_variables < 1 || p.num_variables > kMaxVariables) {
    return "an LMI program needs 1.." + to_string(kMaxVariables) + " variables, got " +
           to_string(p.num_variables);
  }
  if (p.objective.size() != p.num_variables) {
    return "the objective has " + to_string(p.objective.size()) + " entries for " +
           to_string(p.num_variables) + " variables";
  }
  if (!p.objective.allFinite()) return "the objective has a non-finite entry";
  if (p.blocks.empty()) return "an LMI program needs at least one block";

  std::vector<bool> used(p.num_variables, false);
  long total = 0;
  for (std::size_t b = 0; b < p.blocks.size(); ++b) {
    const LmiBlock& blk = p.blocks[b];
    const Eigen::Index s = blk.constant.rows();
    const std::string at = "block " + to_string(b) + ": ";
    if (s < 1 || blk.constant.cols() != s) {
      return at + "the constant matrix is " + to_string(blk.constant.rows()) + "x" +
             to_string(blk.constant.cols()) + ", expected square and non-empty";
    }
    total += s;
    if (!blk.constant.allFinite()) return at + "the constant matrix has a non-finite entry";
    if (!is_symmetric(blk.constant)) return at + "the constant matrix is not symmetric";
    for (const auto& [var, F] : blk.terms) {
      if (var < 0 || var >= p.num_variables) {
        return at + "variable index " + to_string(var) + " is out of range";
      }
      const std::string matrix = at + "the matrix of variable " + to_string(var);
      if (F.rows() != s || F.cols() != s) {
        return matrix + " is " + to_string(F.rows()) + "x" + to_string(F.cols()) + ", expected " +
               to_string(s) + "x" + to_string(s);
      }
      if (!F.allFinite()) return matrix + " has a non-finite entry";
      if (!is_symmetric(F)) return matrix + " is not symmetric";
      if ((F.array() != 0.0).any()) used[var] = true;
    }
  }
  if (total > kMaxTotalSize) {
    return "the blocks add up to " + to_string(total) + " rows, more than " +
           to_string(kMaxTotalSize);
  }
  for (int i = 0; i < p.num_variables; ++i) {
    if (!used[i])
      return "variable " + to_string(i) + " appears in no block (CSDP rejects empty constraints)";
  }
  return "";
}

SdpSolution solve_lmi_program(const LmiProgram& prog, const SdpSettings& settings) {
  SdpSolution out;
  // reject anything CSDP would exit() on, and bad settings
  out.message = validate_lmi_program(prog);
  if (out.message.empty() && !(settings.axtol > 0 && settings.atytol > 0 && settings.objtol > 0 &&
                               settings.max_iterations > 0 && settings.max_iterations <= 10000)) {
    out.message = "SDP settings must be positive tolerances and 1..10000 iterations";
  }
  if (!out.message.empty()) {
    out.status = SdpStatus::kInvalidInput;
    return out;
  }
  auto inaccurate = [&out](const char* why) {
    out.status = SdpStatus::kInaccurate;
    out.message = why;
    return out;
  };

  // the program in CSDP's structures: C = F0, A_i = -F_i, a = c
  CsdpProblem pr;
  const int nb = static_cast<int>(prog.blocks.size());
  pr.k = prog.num_variables;
  pr.C.nblocks = nb;
  pr.C.blocks = static_cast<blockrec*>(std::calloc(nb + 1, sizeof(blockrec)));
  pr.a = static_cast<double*>(std::calloc(pr.k + 1, sizeof(double)));
  pr.constraints = static_cast<constraintmatrix*>(std::calloc(pr.k + 1, sizeof(constraintmatrix)));
  if (pr.C.blocks == nullptr || pr.a == nullptr || pr.constraints == nullptr)
    return inaccurate("out of memory building the SDP");
  for (int i = 0; i < pr.k; ++i) pr.a[i + 1] = prog.objective[i];

  // constant blocks, written from the upper triangle so they are exactly symmetric
  std::vector<Eigen::MatrixXd> coef(static_cast<std::size_t>(nb) * pr.k);
  for (int b = 0; b < nb; ++b) {
    const Eigen::MatrixXd& F0 = prog.blocks[b].constant;
    const int s = static_cast<int>(F0.rows());
    pr.n += s;
    blockrec& rec = pr.C.blocks[b + 1];
    rec.blockcategory = MATRIX;
    rec.blocksize = s;
    rec.data.mat =
        static_cast<double*>(std::calloc(static_cast<std::size_t>(s) * s, sizeof(double)));
    if (rec.data.mat == nullptr) return inaccurate("out of memory building the SDP");
    for (int j = 1; j <= s; ++j) {
      for (int i = 1; i <= j; ++i) {
        const double v = F0(i - 1, j - 1);
        rec.data.mat[ijtok(i, j, s)] = v;
        rec.data.mat[ijtok(j, i, s)] = v;
      }
    }
    // the variables' matrices in this block (repeated terms add up)
    for (const auto& [var, F] : prog.blocks[b].terms) {
      Eigen::MatrixXd& m = coef[static_cast<std::size_t>(var) * nb + b];
      if (m.size() == 0) m = Eigen::MatrixXd::Zero(s, s);
      m += F;
    }
  }

  // constraint i: the upper-triangle nonzeros of A_i = -F_i, blocks in increasing order
  for (int var = 0; var < pr.k; ++var) {
    sparseblock** tail = &pr.constraints[var + 1].blocks;
    for (int b = 0; b < nb; ++b) {
      const Eigen::MatrixXd& F = coef[static_cast<std::size_t>(var) * nb + b];
      if (F.size() == 0) continue;
      const int s = static_cast<int>(F.rows());
      int count = 0;
      for (int j = 0; j < s; ++j) {
        for (int i = 0; i <= j; ++i) count += (F(i, j) != 0.0);
      }
      if (count == 0) continue;
      auto* p = static_cast<sparseblock*>(std::calloc(1, sizeof(sparseblock)));
      if (p == nullptr) return inaccurate("out of memory building the SDP");
      *tail = p;
      tail = &p->next;
      p->entries = static_cast<double*>(std::calloc(count + 1, sizeof(double)));
      p->iindices = static_cast<int*>(std::calloc(count + 1, sizeof(int)));
      p->jindices = static_cast<int*>(std::calloc(count + 1, sizeof(int)));
      if (p->entries == nullptr || p->iindices == nullptr || p->jindices == nullptr)
        return inaccurate("out of memory building the SDP");
      p->blocknum = b + 1;
      p->blocksize = s;
      p->constraintnum = var + 1;
      p->numentries = count;
      int e = 0;
      for (int j = 0; j < s; ++j) {
        for (int i = 0; i <= j; ++i) {
          if (F(i, j) == 0.0) continue;
          ++e;
          p->entries[e] = -F(i, j);
          p->iindices[e] = i + 1;
          p->jindices[e] = j + 1;
        }
      }
      // dense or sparse handling inside CSDP (the rule easy_sdp uses)
      const double kk = pr.k, nnz = count, bs = s;
      p->issparse = (kk * kk * nnz * nnz > 0.125 * kk * bs * bs * bs && count > 5) ? 0 : 1;
    }
  }

  std::lock_guard<std::mutex> lock(csdp_mutex());

  // workspace, cross links by block, fill structure, sorted entries
  CsdpWorkspace ws;
  for (blockmatrix* m : ws.full()) alloc_mat(pr.C, m);
  for (blockmatrix* m : ws.packed()) alloc_mat_packed(pr.C, m);
  const std::size_t nk = static_cast<std::size_t>(std::max(pr.n, pr.k)) + 1;
  for (double*& w : ws.workvec) w = ws.vec(nk);
  ws.diagO = ws.vec(nk);
  for (double** v : {&ws.besty, &ws.rhs, &ws.dy, &ws.dy1, &ws.Fp}) *v = ws.vec(pr.k + 1);
  const std::size_t ldam = (pr.k % 2 == 0) ? pr.k + 1 : pr.k;
  ws.O = ws.vec(ldam * ldam);
  ws.byblocks = static_cast<sparseblock**>(std::calloc(nb + 1, sizeof(sparseblock*)));
  if (!ws.allocated()) return inaccurate("out of memory allocating the CSDP workspace");
  std::vector<sparseblock*> last_in_block(nb + 1, nullptr);
  for (int i = 1; i <= pr.k; ++i) {
    for (sparseblock* p = pr.constraints[i].blocks; p != nullptr; p = p->next) {
      p->nextbyblock = nullptr;
      if (last_in_block[p->blocknum] == nullptr) {
        ws.byblocks[p->blocknum] = p;
      } else {
        last_in_block[p->blocknum]->nextbyblock = p;
      }
      last_in_block[p->blocknum] = p;
    }
  }
  makefill(pr.k, pr.C, pr.constraints, &ws.fill, ws.work1, 0);
  sort_entries(pr.k, pr.C, pr.constraints);

  // CSDP's default starting point and its documented default parameters,
  // set here rather than read from param.csdp
  initsoln(pr.n, pr.k, pr.C, pr.a, pr.constraints, &pr.X, &pr.y, &pr.Z);
  if (pr.y == nullptr || pr.X.blocks == nullptr || pr.Z.blocks == nullptr)
    return inaccurate("out of memory building the CSDP starting point");
  paramstruc params;
  params.axtol = settings.axtol;
  params.atytol = settings.atytol;
  params.objtol = settings.objtol;
  params.pinftol = 1.0e8;
  params.dinftol = 1.0e8;
  params.maxiter = settings.max_iterations;
  params.minstepfrac = 0.90;
  params.maxstepfrac = 0.97;
  params.minstepp = 1.0e-8;
  params.minstepd = 1.0e-8;
  params.usexzgap = 1;
  params.tweakgap = 0;
  params.affine = 0;
  params.perturbobj = 1;
  params.fastmode = 0;
  const int printlevel = 0;

  double pobj = 0.0, dobj = 0.0;
  const int ret =
      sdp(pr.n, pr.k, pr.C, pr.a, 0.0, pr.constraints, ws.byblocks, ws.fill, pr.X, pr.y, pr.Z,
          ws.cholxinv, ws.cholzinv, &pobj, &dobj, ws.work1, ws.work2, ws.work3, ws.workvec[0],
          ws.workvec[1], ws.workvec[2], ws.workvec[3], ws.workvec[4], ws.workvec[5], ws.workvec[6],
          ws.workvec[7], ws.diagO, ws.bestx, ws.besty, ws.bestz, ws.Zi, ws.O, ws.rhs, ws.dZ, ws.dX,
          ws.dy, ws.dy1, ws.Fp, printlevel, params);
  out.csdp_code = ret;

  // only a clean solve gives numbers
  std::ostringstream msg;
  msg << "CSDP returned " << ret << " (" << csdp_code_meaning(ret) << ")";
  out.status = ret == 0   ? SdpStatus::kSolved
               : ret == 1 ? SdpStatus::kUnbounded
               : ret == 2 ? SdpStatus::kInfeasible
                          : SdpStatus::kInaccurate;
  if (out.status != SdpStatus::kSolved) {
    out.message = msg.str();
    return out;
  }
  out.y.resize(pr.k);
  for (int i = 0; i < pr.k; ++i) out.y[i] = pr.y[i + 1];
  if (!out.y.allFinite()) {
    out.y.resize(0);
    return inaccurate("CSDP returned non-finite variables");
  }
  out.objective = prog.objective.dot(out.y);
  return out;
}

}  // namespace auvdive
