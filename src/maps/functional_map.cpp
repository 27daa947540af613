// Functional maps (Ovsjanikov et al. 2012): dense matrix readers (.npy, text), Laplace–Beltrami eigenbases
// (Spectra) and the transport z_B = Φ_B C Φ_Aᵀ M_A z_A.
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <cstdint>
#include <cctype>
#include <cstring>
#include <fstream>
#include <numeric>

#include "common/numbers.h"
#include "homap/error.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "maps/text.h"
#include "maps/transport.h"

namespace homap {
namespace {

std::string shape_string(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

bool has_extension(const std::string& path, const std::string& ext) {
  return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

// Finds `'key' :` in a .npy header (a Python dict literal) and passes the position after it to `accept`; true
// once one occurrence is accepted. Hand-written: <regex> is slow to compile (docs/dependencies.md).
template <class Accept>
bool npy_header_value(const std::string& header, const std::string& key, Accept accept) {
  const std::string quoted = "'" + key + "'";
  for (size_t at = header.find(quoted); at != std::string::npos; at = header.find(quoted, at + 1)) {
    size_t p = at + quoted.size();
    while (p < header.size() && std::isspace(static_cast<unsigned char>(header[p]))) ++p;
    if (p == header.size() || header[p] != ':') continue;
    ++p;
    while (p < header.size() && std::isspace(static_cast<unsigned char>(header[p]))) ++p;
    if (accept(p)) return true;
  }
  return false;
}

// The text between `open` at header[p] and the next `close`.
bool npy_delimited(const std::string& header, size_t p, char open, char close, std::string& value) {
  if (p == header.size() || header[p] != open) return false;
  const size_t end = header.find(close, p + 1);
  if (end == std::string::npos) return false;
  value = header.substr(p + 1, end - p - 1);
  return true;
}

}  // namespace

Eigen::MatrixXd read_npy(const std::string& path) {
  const std::uintmax_t file_size = check_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  char magic[8];
  if (!in.read(magic, 8) || std::memcmp(magic, "\x93NUMPY", 6) != 0)
    throw InputError(path + ": not a .npy file (bad magic string)");
  const int major = static_cast<unsigned char>(magic[6]);
  uint32_t header_size = 0;
  unsigned char size_bytes[4] = {0, 0, 0, 0};
  const int width = major == 1 ? 2 : 4;
  if (major < 1 || major > 3) throw InputError(path + ": unsupported .npy version " + std::to_string(major));
  if (!in.read(reinterpret_cast<char*>(size_bytes), width)) throw InputError(path + ": truncated .npy header");
  for (int k = width - 1; k >= 0; --k) header_size = header_size << 8 | size_bytes[k];
  if (header_size > (1u << 20)) throw InputError(path + ": .npy header too large");
  std::string header(header_size, '\0');
  if (!in.read(header.data(), header_size)) throw InputError(path + ": truncated .npy header");

  std::string descr;
  if (!npy_header_value(header, "descr", [&](size_t p) { return npy_delimited(header, p, '\'', '\'', descr); }))
    throw InputError(path + ": .npy header has no 'descr'");
  size_t item = 0;
  if (descr == "<f8") item = 8;
  else if (descr == "<f4") item = 4;
  else throw InputError(path + ": .npy dtype '" + descr + "' is not supported (need little-endian float64 or float32)");
  bool fortran = false;
  const auto order = [&](size_t p) {
    fortran = header.compare(p, 4, "True") == 0;
    return fortran || header.compare(p, 5, "False") == 0;
  };
  if (!npy_header_value(header, "fortran_order", order))
    throw InputError(path + ": .npy header has no 'fortran_order'");
  std::string dims;
  if (!npy_header_value(header, "shape", [&](size_t p) { return npy_delimited(header, p, '(', ')', dims); }))
    throw InputError(path + ": .npy header has no 'shape'");
  std::vector<long long> shape;
  for (size_t p = 0; p < dims.size();) {  // the digit runs of "(rows, cols)", "(n,)" or "()"
    if (!std::isdigit(static_cast<unsigned char>(dims[p]))) {
      ++p;
      continue;
    }
    size_t end = p;
    while (end < dims.size() && std::isdigit(static_cast<unsigned char>(dims[end]))) ++end;
    long long extent = 0;
    if (!common::parse_integer(dims.substr(p, end - p), extent) || extent > (1ll << 31))
      throw InputError(path + ": .npy shape (" + dims + ") has an extent beyond 2^31");
    shape.push_back(extent);
    p = end;
  }
  if (shape.size() > 2) throw InputError(path + ": .npy array has " + std::to_string(shape.size()) + " dimensions, need 1 or 2");
  const long long rows = shape.empty() ? 1 : shape[0], cols = shape.size() == 2 ? shape[1] : 1;
  // Checked before allocating: the declared values must be in the file.
  const std::uintmax_t data_bytes = file_size - std::min<std::uintmax_t>(file_size, 8 + width + header_size);
  if ((long double)rows * (long double)cols * item > (long double)data_bytes)
    throw InputError(path + ": .npy header declares " + shape_string(rows, cols) + " values of " +
                     std::to_string(item) + " bytes, but the file holds only " + std::to_string(data_bytes) +
                     " bytes of data");

  std::vector<char> data(size_t(rows * cols) * item);
  if (!in.read(data.data(), std::streamsize(data.size())))
    throw InputError(path + ": .npy data truncated (expected " + shape_string(rows, cols) + " values)");
  Eigen::MatrixXd M(rows, cols);
  for (long long i = 0; i < rows * cols; ++i) {
    double x;
    if (item == 8) {
      std::memcpy(&x, data.data() + i * 8, 8);
    } else {
      float f;
      std::memcpy(&f, data.data() + i * 4, 4);
      x = f;
    }
    if (!std::isfinite(x)) throw InputError(path + ": .npy value " + std::to_string(i) + " is not finite");
    if (fortran) M(i % rows, i / rows) = x;
    else M(i / cols, i % cols) = x;
  }
  return M;
}

Eigen::MatrixXd read_dense_matrix(const std::string& path) {
  if (has_extension(path, ".npy")) return read_npy(path);
  maps_detail::TextLines lines(path);
  std::vector<std::string_view> t;
  std::vector<double> values;
  size_t cols = 0, rows = 0;
  while (lines.next(t)) {
    if (rows == 0) cols = t.size();
    if (t.size() != cols)
      lines.fail("row has " + std::to_string(t.size()) + " values, the first row has " + std::to_string(cols));
    for (auto token : t) values.push_back(lines.real(token, "matrix entry"));
    ++rows;
  }
  if (rows == 0) throw InputError(path + ": empty matrix");
  return Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(values.data(),
                                                                                            Index(rows), Index(cols));
}

namespace {

// (A − σI)⁻¹ for Spectra's shift-invert mode, with A = M^{-1/2} L M^{-1/2} factored by CHOLMOD.
class ShiftInvertOperator {
 public:
  using Scalar = double;
  explicit ShiftInvertOperator(SparseMatrix A) : A_(std::move(A)) {}
  Eigen::Index rows() const { return A_.rows(); }
  Eigen::Index cols() const { return A_.cols(); }
  void set_shift(double sigma) {
    SparseMatrix shifted = A_;
    for (Index i = 0; i < Index(A_.rows()); ++i) shifted.coeffRef(i, i) -= sigma;
    solver_ = std::make_unique<PositiveDefiniteSolver>(shifted);
  }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, A_.rows());
    Eigen::Map<Eigen::VectorXd>(y_out, A_.rows()) = solver_->solve(x);
  }

 private:
  SparseMatrix A_;
  std::unique_ptr<PositiveDefiniteSolver> solver_;
};

}  // namespace

Eigen::MatrixXd laplacian_eigenbasis(const Surface& s, Index k, Eigen::VectorXd* eigenvalues) {
  const Index n = s.num_vertices();
  if (k < 1 || k >= n)
    throw InputError(s.source() + ": eigenbasis size " + std::to_string(k) + " must be in [1, " +
                     std::to_string(n - 1) + "]");
  const Eigen::VectorXd m = lumped_mass(s);
  if (!(m.minCoeff() > 0)) throw InputError(s.source() + ": a vertex has zero lumped mass (degenerate faces)");
  const Eigen::VectorXd d = m.cwiseSqrt().cwiseInverse();
  SparseMatrix A = d.asDiagonal() * cotan_laplacian(s) * d.asDiagonal();
  // σ slightly below the zero eigenvalue keeps A − σI positive definite.
  const double sigma = -1e-8 * A.diagonal().mean();
  ShiftInvertOperator op(std::move(A));
  const Index ncv = std::min(n, std::max(2 * k + 1, k + 20));
  Spectra::SymEigsShiftSolver<ShiftInvertOperator> eigs(op, k, ncv, sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10, Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw NumericalError(s.source() + ": Laplacian eigenbasis (k = " + std::to_string(k) + ") did not converge");
  Eigen::VectorXd lambda = eigs.eigenvalues();
  Eigen::MatrixXd psi = eigs.eigenvectors();
  std::vector<Index> order(static_cast<size_t>(k));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Index i, Index j) { return lambda[i] < lambda[j]; });
  Eigen::MatrixXd phi(n, k);
  if (eigenvalues) eigenvalues->resize(k);
  for (Index j = 0; j < k; ++j) {
    phi.col(j) = d.asDiagonal() * psi.col(order[size_t(j)]);  // Φᵀ M Φ = Ψᵀ Ψ = I
    if (eigenvalues) (*eigenvalues)[j] = lambda[order[size_t(j)]];
  }
  return phi;
}

namespace {

class FunctionalMap final : public InputMap {
 public:
  FunctionalMap(const Surface& a, const Surface& b, Eigen::MatrixXd C, Eigen::MatrixXd basis_a,
                Eigen::MatrixXd basis_b, const FunctionalMapOptions& options)
      : C_(std::move(C)), basis_b_(std::move(basis_b)), options_(options) {
    if (options.transposed) C_.transposeInPlace();
    if (basis_a.rows() != a.num_vertices())
      throw InputError("functional map: basis of A is " + shape_string(basis_a.rows(), basis_a.cols()) +
                       ", but A has " + std::to_string(a.num_vertices()) + " vertices");
    if (basis_b_.rows() != b.num_vertices())
      throw InputError("functional map: basis of B is " + shape_string(basis_b_.rows(), basis_b_.cols()) +
                       ", but B has " + std::to_string(b.num_vertices()) + " vertices");
    if (C_.rows() != basis_b_.cols() || C_.cols() != basis_a.cols())
      throw InputError("functional map: C is " + shape_string(C_.rows(), C_.cols()) + (options.transposed ? " (after transposing)" : "") +
                       ", but must be k_B x k_A = " + shape_string(basis_b_.cols(), basis_a.cols()));
    if (!C_.allFinite() || !basis_a.allFinite() || !basis_b_.allFinite())
      throw InputError("functional map: non-finite entries in C or the bases");
    if (C_.isZero(0)) throw InputError("functional map: C is all zero (it maps every function to 0)");
    // Φ_Aᵀ M_A: the M_A-orthogonal projection onto A's basis.
    analysis_a_ = basis_a.transpose() * lumped_mass(a).asDiagonal();
    smoothness_ = maps_detail::smoothness_term(b, options.transport.smoothness_weight);
  }

  Eigen::MatrixXcd transport(const Eigen::MatrixXcd& fields_on_a, TransportStats& stats) const override {
    maps_detail::check_fields(Index(analysis_a_.cols()), fields_on_a, "fmap");
    stats = {};
    stats.kind = "fmap";
    const Eigen::MatrixXcd coefficients = C_.cast<std::complex<double>>() * (analysis_a_.cast<std::complex<double>>() * fields_on_a);
    Eigen::MatrixXcd z = basis_b_.cast<std::complex<double>>() * coefficients;
    const std::vector<char> bad = maps_detail::near_zero_rows(z, options_.transport.near_zero_modulus);
    stats.samples = Index(z.rows());
    maps_detail::fill_harmonically(smoothness_, z, bad, options_.transport, stats);
    return z;
  }

  std::string kind() const override { return "fmap"; }

 private:
  Eigen::MatrixXd C_, basis_b_, analysis_a_;
  SparseMatrix smoothness_;
  FunctionalMapOptions options_;
};

}  // namespace

std::unique_ptr<InputMap> make_functional_map(const Surface& a, const Surface& b, Eigen::MatrixXd C,
                                              Eigen::MatrixXd basis_a, Eigen::MatrixXd basis_b,
                                              const FunctionalMapOptions& options) {
  return std::make_unique<FunctionalMap>(a, b, std::move(C), std::move(basis_a), std::move(basis_b), options);
}

std::unique_ptr<InputMap> functional_map(const Surface& a, const Surface& b, const std::string& c_path,
                                         const std::string& basis_a_path, const std::string& basis_b_path,
                                         const FunctionalMapOptions& options) {
  Eigen::MatrixXd C = read_dense_matrix(c_path);
  if (basis_a_path.empty() != basis_b_path.empty())
    throw InputError(c_path + ": give both bases or neither (then homap computes them)");
  if (!basis_a_path.empty()) {
    Eigen::MatrixXd basis_a = read_dense_matrix(basis_a_path), basis_b = read_dense_matrix(basis_b_path);
    try {
      return make_functional_map(a, b, std::move(C), std::move(basis_a), std::move(basis_b), options);
    } catch (const InputError& e) {
      throw InputError(c_path + ": " + e.what());
    }
  }
  if (C.rows() != C.cols())
    throw InputError(c_path + ": C is " + shape_string(C.rows(), C.cols()) +
                     "; computed eigenbases need a square C (give both bases for k_B != k_A)");
  if (C.isZero(0)) throw InputError(c_path + ": C is all zero (it maps every function to 0)");
  const Index k = Index(C.rows());
  Eigen::MatrixXd basis_a = laplacian_eigenbasis(a, k), basis_b = laplacian_eigenbasis(b, k);
  return make_functional_map(a, b, std::move(C), std::move(basis_a), std::move(basis_b), options);
}

}  // namespace homap
