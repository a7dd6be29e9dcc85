#pragma once
// Checkpoint files (DIR/checkpoint.bin): the whole state of a run, written
// atomically (DIR/checkpoint.bin.tmp, then rename) and read back only after it has
// been verified whole.
//
// Format (version 3), all integers little-endian as the machine writes them:
//   "HOTPRESS-CHECKPOINT\n"          20 bytes of magic
//   uint32  format version           (this code reads exactly 4)
//   uint64  payload size [bytes]
//   uint64  FNV-1a 64 of the payload
//   payload                          the scene as run (text), then the state
//                                    (run/run_checkpoint.h; version 2: the run
//                                    state split into loop, interface, statistics)
// A file with another magic, another version, another size or checksum is
// refused with a message that says which; nothing of it is used.
//
// The payload is written and read by the same functions: io(Archive &, T &)
// with Archive = CheckpointWriter or CheckpointReader, so the two directions
// cannot drift apart. Trivially copyable values and vectors of them are
// stored as bytes; strings and vectors of other types element by element;
// aggregates through a std::tie of their members (a member tie() or a tuple).

#include "common/stop_signals.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace hotpress::run
{
  /// A checkpoint that cannot be used (missing, foreign, other version, corrupt).
  class CheckpointError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  // 2: the redesigned run state; DemSystem::State lost modulus_scale.
  // 3: particle radius growth (mass conservation), MaxwellState::neck_law,
  //    smooth activation and growth in the DEM state.
  // 5: the Maxwell history as arrays (dem::MaxwellStore).
  // 6: the equal-period mass scaling state (DemSystem::State::period_radius).
  // 7: DemSystem::State without the wall slots (the per-particle gather is
  //    gone); bonds beyond the skin stay listed (docs/model.md section 4.7).
  // 8: DemCounters::list_extensions (the neighbour lists extended for a few
  //    fast particles, docs/model.md section 6.6).
  constexpr std::uint32_t checkpoint_format_version = 8;

  class CheckpointWriter
  {
  public:
    void bytes(const void *p, const std::size_t n)
    {
      data_.append(static_cast<const char *>(p), n);
    }
    const std::string &data() const { return data_; }

  private:
    std::string data_;
  };

  class CheckpointReader
  {
  public:
    explicit CheckpointReader(const std::string &payload) : data_(payload) {}
    void bytes(void *p, const std::size_t n)
    {
      if (n > data_.size() - pos_)
        throw CheckpointError("checkpoint payload ends early (corrupt or written by another build)");
      std::memcpy(p, data_.data() + pos_, n);
      pos_ += n;
    }
    bool at_end() const { return pos_ == data_.size(); }

  private:
    const std::string &data_;
    std::size_t        pos_ = 0;
  };

  namespace checkpoint_detail
  {
    template <class T, class = void>
    struct has_tie : std::false_type
    {};
    template <class T>
    struct has_tie<T, std::void_t<decltype(std::declval<T &>().tie())>> : std::true_type
    {};
    template <class T>
    struct is_vector : std::false_type
    {};
    template <class T, class A>
    struct is_vector<std::vector<T, A>> : std::true_type
    {};
    template <class T>
    struct is_tuple : std::false_type
    {};
    template <class... T>
    struct is_tuple<std::tuple<T...>> : std::true_type
    {};
    template <class T>
    struct is_array : std::false_type
    {};
    template <class T, std::size_t N>
    struct is_array<std::array<T, N>> : std::true_type
    {};
  } // namespace checkpoint_detail

  template <class A, class T>
  void io(A &a, T &v);

  template <class A>
  void io_size(A &a, std::size_t &n)
  {
    std::uint64_t m = n;
    a.bytes(&m, sizeof m);
    if constexpr (std::is_same_v<A, CheckpointReader>)
      {
        if (m > (std::uint64_t(1) << 40))
          throw CheckpointError("checkpoint holds an implausible length (corrupt)");
        n = std::size_t(m);
      }
  }

  template <class A, class T>
  void io(A &a, T &v)
  {
    using namespace checkpoint_detail;
    using U = std::remove_cv_t<T>;
    if constexpr (is_tuple<U>::value)
      std::apply([&a](auto &...x) { (io(a, x), ...); }, v);
    else if constexpr (has_tie<U>::value)
      {
        auto t = v.tie();
        io(a, t);
      }
    else if constexpr (std::is_same_v<U, std::string>)
      {
        std::size_t n = v.size();
        io_size(a, n);
        v.resize(n);
        if (n)
          a.bytes(v.data(), n);
      }
    else if constexpr (is_vector<U>::value)
      {
        using E       = typename U::value_type;
        std::size_t n = v.size();
        io_size(a, n);
        if constexpr (std::is_same_v<E, bool>)
          {
            v.resize(n);
            for (std::size_t k = 0; k < n; ++k)
              {
                bool b = v[k];
                a.bytes(&b, sizeof b);
                v[k] = b;
              }
          }
        else
          {
            v.resize(n);
            if constexpr (std::is_trivially_copyable_v<E>)
              {
                if (n)
                  a.bytes(v.data(), n * sizeof(E));
              }
            else
              for (auto &e : v)
                io(a, e);
          }
      }
    else if constexpr (is_array<U>::value && !std::is_trivially_copyable_v<U>)
      {
        for (auto &e : v)
          io(a, e);
      }
    else
      {
        static_assert(std::is_trivially_copyable_v<U>, "io(): no checkpoint representation");
        a.bytes(&v, sizeof v);
      }
  }

  // SIGINT/SIGTERM during a run: StopSignals and stop_requested() (common/stop_signals.h).

  /// Writes @p payload as DIR/checkpoint.bin (via checkpoint.bin.tmp and a rename; throws
  /// OutputError naming the file and the OS error).
  void write_checkpoint_file(const std::string &dir, const std::string &payload);
  /// Reads and verifies DIR/checkpoint.bin; returns the payload. Throws
  /// CheckpointError naming the file and what is wrong.
  std::string read_checkpoint_file(const std::string &dir);
  std::string checkpoint_path(const std::string &dir);
} // namespace hotpress::run
