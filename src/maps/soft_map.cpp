// Soft maps: a non-negative sparse matrix of weights (Matrix Market), rows normalized.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "homap/error.h"
#include "homap/io.h"
#include "homap/maps.h"
#include "maps/text.h"
#include "maps/transport.h"

namespace homap {

namespace {

/// The reader; expected_rows/cols >= 0 (a soft map's |V_B| x |V_A|) are checked before anything is allocated.
SparseMatrix read_matrix_market(const std::string& path, bool nonnegative, long long expected_rows,
                                long long expected_cols, bool transposed) {
  const std::uintmax_t file_size = check_input_file(path);
  std::string banner;
  {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open file");
    std::getline(in, banner);
    if (banner.rfind("\xEF\xBB\xBF", 0) == 0) banner.erase(0, 3);  // UTF-8 byte order mark
  }
  std::string lower = banner;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  std::istringstream words(lower);
  std::string tag, object, format, field, symmetry;
  words >> tag >> object >> format >> field >> symmetry;
  if (tag != "%%matrixmarket" || object != "matrix")
    throw InputError(path + ":1: not a Matrix Market file (expected '%%MatrixMarket matrix ...')");
  if (format != "coordinate")
    throw InputError(path + ":1: Matrix Market format '" + format + "' is not supported (need 'coordinate')");
  if (field != "real" && field != "integer" && field != "pattern")
    throw InputError(path + ":1: Matrix Market field '" + field + "' is not supported (need real, integer or pattern)");
  if (symmetry != "general" && symmetry != "symmetric")
    throw InputError(path + ":1: Matrix Market symmetry '" + symmetry + "' is not supported (need general or symmetric)");
  const bool pattern = field == "pattern", symmetric = symmetry == "symmetric";

  maps_detail::TextLines lines(path, '%');  // the banner is a '%' line too
  std::vector<std::string_view> t;
  if (!lines.next(t)) throw InputError(path + ": missing size line 'rows cols entries'");
  lines.expect_tokens(t, 3, "rows cols entries");
  const long long rows = lines.integer(t[0], "row count"), cols = lines.integer(t[1], "column count"),
                  entries = lines.integer(t[2], "entry count");
  if (rows < 1 || cols < 1 || entries < 0 || rows > (1ll << 30) || cols > (1ll << 30))
    lines.fail("invalid matrix size " + std::to_string(rows) + " x " + std::to_string(cols) + " with " +
               std::to_string(entries) + " entries");
  if (expected_rows >= 0 && (rows != (transposed ? expected_cols : expected_rows) ||
                             cols != (transposed ? expected_rows : expected_cols)))
    lines.fail("matrix is " + std::to_string(rows) + " x " + std::to_string(cols) + ", but a soft map must be " +
               (transposed ? "|V_A| x |V_B| = " + std::to_string(expected_cols) + " x " +
                                 std::to_string(expected_rows) + " (--softmap-transposed)"
                           : "|V_B| x |V_A| = " + std::to_string(expected_rows) + " x " +
                                 std::to_string(expected_cols)));
  if (symmetric && rows != cols) lines.fail("a symmetric matrix must be square");
  if (entries > rows * cols) lines.fail("more entries than the matrix has cells");
  std::vector<Eigen::Triplet<double>> triplets;
  // Within what the file can hold (an entry line takes at least 4 bytes): a huge declared count in a small
  // file ends in "has N entries, but the size line declares ...", not in a huge allocation.
  triplets.reserve(size_t(std::min<long long>(entries, (long long)(file_size / 4) + 1)) * (symmetric ? 2 : 1));
  long long read = 0;
  while (lines.next(t)) {
    if (read == entries) lines.fail("more than the " + std::to_string(entries) + " entries the size line declares");
    lines.expect_tokens(t, pattern ? 2 : 3, pattern ? "row col" : "row col value");
    const Index i = lines.index(t[0], Index(rows) + 1, "row", 1) - 1;
    const Index j = lines.index(t[1], Index(cols) + 1, "column", 1) - 1;
    const double value = pattern ? 1.0 : lines.real(t[2], "value");
    if (nonnegative && value < 0) lines.fail("negative weight " + std::string(t[2]) + " (soft-map weights must be >= 0)");
    triplets.emplace_back(i, j, value);
    if (symmetric && i != j) triplets.emplace_back(j, i, value);
    ++read;
  }
  if (read < entries)
    throw InputError(path + ": has " + std::to_string(read) + " entries, but the size line declares " +
                     std::to_string(entries));
  SparseMatrix W{Index(rows), Index(cols)};
  W.setFromTriplets(triplets.begin(), triplets.end());  // duplicates are summed, as Matrix Market readers do
  return W;
}

}  // namespace

SparseMatrix read_matrix_market(const std::string& path, bool nonnegative) {
  return read_matrix_market(path, nonnegative, -1, -1, false);
}

namespace {

class SoftMap final : public InputMap {
 public:
  SoftMap(const Surface& a, const Surface& b, SparseMatrix W, const SoftMapOptions& options, const std::string& source)
      : options_(options) {
    const std::string name = source.empty() ? std::string("soft map") : source;
    if (options.transposed) W = SparseMatrix(W.transpose());
    if (W.rows() != b.num_vertices() || W.cols() != a.num_vertices())
      throw InputError(name + ": matrix is " + std::to_string(W.rows()) + " x " + std::to_string(W.cols()) +
                       (options.transposed ? " (after transposing)" : "") + ", but must be |V_B| x |V_A| = " +
                       std::to_string(b.num_vertices()) + " x " + std::to_string(a.num_vertices()));
    Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(W.rows());
    for (Index k = 0; k < W.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(W, k); it; ++it) {
        if (!std::isfinite(it.value()) || it.value() < 0)
          throw InputError(fmt::format("{}: entry ({}, {}) = {} is negative or not finite", name, it.row(), it.col(),
                                       it.value()));
        row_sum[it.row()] += it.value();
      }
    empty_.assign(size_t(W.rows()), 0);
    Index samples = 0;
    for (Index r = 0; r < Index(W.rows()); ++r) {
      empty_[size_t(r)] = !(row_sum[r] > 0);
      samples += !empty_[size_t(r)];
    }
    if (samples == 0) throw InputError(name + ": empty map (every row is zero)");
    for (Index r = 0; r < Index(W.rows()); ++r)
      if (!std::isfinite(row_sum[r]))
        throw InputError(name + ": the weights of row " + std::to_string(r) + " sum to more than a double holds");
    // Divided, not multiplied by 1 / sum: the reciprocal of a subnormal sum (weights ~1e-320) overflows.
    W_ = W;
    for (Index k = 0; k < W_.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(W_, k); it; ++it) it.valueRef() /= row_sum[it.row()];
    stats_.kind = "softmap";
    stats_.samples = samples;
    smoothness_ = maps_detail::smoothness_term(b, options.transport.smoothness_weight);
  }

  Eigen::MatrixXcd transport(const Eigen::MatrixXcd& fields_on_a, TransportStats& stats) const override {
    maps_detail::check_fields(Index(W_.cols()), fields_on_a, stats_.kind);
    stats = stats_;
    Eigen::MatrixXcd z = W_ * fields_on_a;
    std::vector<char> bad = maps_detail::near_zero_rows(z, options_.transport.near_zero_modulus);
    for (size_t v = 0; v < bad.size(); ++v) bad[v] |= empty_[v];
    maps_detail::fill_harmonically(smoothness_, z, bad, options_.transport, stats);
    return z;
  }

  std::string kind() const override { return stats_.kind; }

 private:
  SoftMapOptions options_;
  TransportStats stats_;
  SparseMatrix W_, smoothness_;
  std::vector<char> empty_;
};

}  // namespace

std::unique_ptr<InputMap> make_soft_map(const Surface& a, const Surface& b, SparseMatrix W,
                                        const SoftMapOptions& options, const std::string& source) {
  return std::make_unique<SoftMap>(a, b, std::move(W), options, source);
}

std::unique_ptr<InputMap> soft_map(const Surface& a, const Surface& b, const std::string& path,
                                   const SoftMapOptions& options) {
  return make_soft_map(a, b, read_matrix_market(path, true, b.num_vertices(), a.num_vertices(), options.transposed),
                       options, path);
}

}  // namespace homap
