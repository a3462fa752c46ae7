#include "physics/solvers/SweepOrder.h"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tether {

template <int D>
void SweepOrder<D>::arrange(const SolverSettings& settings, size_t count) {
  if (settings.order == RowOrder::Forward) {
    order_.clear();
    return;
  }
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), 0);
  if (settings.order == RowOrder::Reverse) {
    std::reverse(order_.begin(), order_.end());
    return;
  }
  // Shuffled: Fisher-Yates from our own generator (std::shuffle may differ by library).
  if (!seeded_ || seed_ != settings.seed) {
    shuffle_.seed(settings.seed);
    seed_ = settings.seed;
    seeded_ = true;
  }
  for (size_t i = order_.size(); i > 1; --i) {
    const size_t j = size_t(shuffle_() % i);
    std::swap(order_[i - 1], order_[j]);
  }
}

template <int D>
void SweepOrder<D>::saveState(std::vector<double>& out) const {
  out.push_back(seeded_ ? 1.0 : 0.0);
  out.push_back(double(seed_));
  std::ostringstream words;  // the standard's text form of the engine: its state, exactly
  words << shuffle_;
  std::istringstream in(words.str());
  for (unsigned long word; in >> word;) out.push_back(double(word));
}

template <int D>
void SweepOrder<D>::restoreState(std::span<const double> in, const char* solverName) {
  if (in.size() != 2 + std::mt19937::state_size + 1) {
    throw std::invalid_argument(std::string(solverName) + ": a saved state of " + std::to_string(3 + std::mt19937::state_size) +
                                " numbers expected");
  }
  seeded_ = in[0] != 0.0;
  seed_ = unsigned(in[1]);
  std::ostringstream words;
  for (size_t i = 2; i < in.size(); ++i) words << (unsigned long)(in[i]) << ' ';
  std::istringstream text(words.str());
  text >> shuffle_;
}

template class SweepOrder<2>;
template class SweepOrder<3>;

}  // namespace tether
