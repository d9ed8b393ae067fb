// The binary format between a controller and a robot (or a plant process) over UDP: one
// datagram a packet, version 1. Little-endian, IEEE 754 binary64, no padding:
//
//   offset  size  field
//   0       4     magic "FZRT" (bytes 'F' 'Z' 'R' 'T')
//   4       2     version (1)
//   6       1     kind: 1 state, 2 command, 3 hello, 4 start, 5 end of run
//   7       1     joints n (1 to kMaxJoints)
//   8       8     sequence (uint64): a state's sample index k; a command repeats the sequence of
//                 the state it answers; hello, start and end carry the next k
//   16      8     stamp (int64, ns of CLOCK_MONOTONIC): a state's sampling time (its period's
//                 deadline at the plant); a command's send time at the controller
//   24      8 n   state: q [rad]; command: tau [N m]
//   24+8n   8 n   state: qd [rad/s]
//
// Sizes: state 24 + 16 n bytes, command 24 + 8 n, hello, start and end 24. The plant sends
// hello until the controller answers start; then state k at each period's deadline, and the
// controller answers command k; end after the last state. A packet of another size, magic,
// version, kind or joint count, or with a non-finite value, is bad: counted and dropped, never
// applied. Pure functions, no I/O: the firmware could speak it too. docs/DESIGN.md, "The
// realtime loop", has the whole protocol.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "../control/types.hpp"
#include "../core/joint_count.hpp"

namespace fuzzyarm {
namespace rt {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the wire format is written in host order");

inline constexpr std::uint16_t kWireVersion = 1;
inline constexpr unsigned char kWireMagic[4] = {'F', 'Z', 'R', 'T'};
inline constexpr std::size_t kHeaderBytes = 24;
inline constexpr std::size_t kMaxPacketBytes = kHeaderBytes + 16 * kMaxJoints;

enum class PacketKind : std::uint8_t { State = 1, Command = 2, Hello = 3, Start = 4, End = 5 };

// What a received datagram is (anything but Ok is dropped and counted by its reason).
enum class PacketCheck : std::uint8_t {
  Ok,
  WrongSize,     // not the size its kind and joint count give (truncated, padded, another format)
  WrongMagic,    // not this format at all
  WrongVersion,  // this format, another version
  WrongKind,     // a kind this side does not receive
  WrongJoints,   // another joint count than the link's
  NonFinite,     // a NaN or an infinity in q, qd or tau
};

inline const char* to_string(PacketCheck c) noexcept {
  switch (c) {
    case PacketCheck::Ok:
      return "ok";
    case PacketCheck::WrongSize:
      return "wrong size";
    case PacketCheck::WrongMagic:
      return "wrong magic";
    case PacketCheck::WrongVersion:
      return "wrong version";
    case PacketCheck::WrongKind:
      return "wrong kind";
    case PacketCheck::WrongJoints:
      return "wrong joint count";
    case PacketCheck::NonFinite:
      return "non-finite value";
  }
  return "?";
}
inline constexpr int kPacketChecks = 7;

struct PacketHeader {
  PacketKind kind = PacketKind::State;
  int joints = 0;
  std::uint64_t sequence = 0;
  std::int64_t stamp = 0;
};

inline std::size_t packet_bytes(PacketKind kind, int joints) noexcept {
  switch (kind) {
    case PacketKind::State:
      return kHeaderBytes + 16 * static_cast<std::size_t>(joints);
    case PacketKind::Command:
      return kHeaderBytes + 8 * static_cast<std::size_t>(joints);
    default:
      return kHeaderBytes;
  }
}

namespace detail {
inline void put_header(unsigned char* out, const PacketHeader& h) noexcept {
  std::memcpy(out, kWireMagic, 4);
  std::memcpy(out + 4, &kWireVersion, 2);
  out[6] = static_cast<unsigned char>(h.kind);
  out[7] = static_cast<unsigned char>(h.joints);
  std::memcpy(out + 8, &h.sequence, 8);
  std::memcpy(out + 16, &h.stamp, 8);
}
template <class Vector>
void put_values(unsigned char* out, const Vector& v) noexcept {
  for (int i = 0; i < v.size(); ++i) {
    const double x = static_cast<double>(v[i]);
    std::memcpy(out + 8 * i, &x, 8);
  }
}
template <class Vector>
bool get_values(const unsigned char* in, int n, Vector& v) noexcept {
  v.resize(n);  // within a fixed capacity: no allocation
  bool finite = true;
  for (int i = 0; i < n; ++i) {
    double x;
    std::memcpy(&x, in + 8 * i, 8);
    finite &= std::isfinite(x);
    v[i] = static_cast<typename Vector::Scalar>(x);
  }
  return finite;
}
}  // namespace detail

// Writes a packet into `out` (room for kMaxPacketBytes); returns its size.
template <int N, class S>
std::size_t encode_state(unsigned char* out, std::uint64_t sequence, std::int64_t stamp,
                         const ArmState<N, S>& x) noexcept {
  const int n = static_cast<int>(x.q.size());
  detail::put_header(out, {PacketKind::State, n, sequence, stamp});
  detail::put_values(out + kHeaderBytes, x.q);
  detail::put_values(out + kHeaderBytes + 8 * n, x.qd);
  return packet_bytes(PacketKind::State, n);
}

template <class Vector>
std::size_t encode_command(unsigned char* out, std::uint64_t sequence, std::int64_t stamp,
                           const Vector& tau) noexcept {
  const int n = static_cast<int>(tau.size());
  detail::put_header(out, {PacketKind::Command, n, sequence, stamp});
  detail::put_values(out + kHeaderBytes, tau);
  return packet_bytes(PacketKind::Command, n);
}

// Hello, start and end: a header only.
inline std::size_t encode_control(unsigned char* out, PacketKind kind, int joints, std::uint64_t sequence,
                                  std::int64_t stamp) noexcept {
  detail::put_header(out, {kind, joints, sequence, stamp});
  return kHeaderBytes;
}

// Reads and checks a header against the link's joint count; the size is checked for its kind.
inline PacketCheck decode_header(const unsigned char* in, std::size_t size, int joints,
                                 PacketHeader& h) noexcept {
  if (size < kHeaderBytes) return PacketCheck::WrongSize;
  if (std::memcmp(in, kWireMagic, 4) != 0) return PacketCheck::WrongMagic;
  std::uint16_t version;
  std::memcpy(&version, in + 4, 2);
  if (version != kWireVersion) return PacketCheck::WrongVersion;
  const unsigned kind = in[6];
  if (kind < 1 || kind > 5) return PacketCheck::WrongKind;
  h.kind = static_cast<PacketKind>(kind);
  h.joints = in[7];
  if (h.joints != joints) return PacketCheck::WrongJoints;
  if (size != packet_bytes(h.kind, joints)) return PacketCheck::WrongSize;
  std::memcpy(&h.sequence, in + 8, 8);
  std::memcpy(&h.stamp, in + 16, 8);
  return PacketCheck::Ok;
}

// The values of a state packet whose header decoded Ok (x sized to the link's joints).
template <int N, class S>
PacketCheck decode_state_values(const unsigned char* in, const PacketHeader& h, ArmState<N, S>& x) noexcept {
  if (h.kind != PacketKind::State) return PacketCheck::WrongKind;
  const bool finite = detail::get_values(in + kHeaderBytes, h.joints, x.q) &
                      detail::get_values(in + kHeaderBytes + 8 * h.joints, h.joints, x.qd);
  return finite ? PacketCheck::Ok : PacketCheck::NonFinite;
}

template <class Vector>
PacketCheck decode_command_values(const unsigned char* in, const PacketHeader& h, Vector& tau) noexcept {
  if (h.kind != PacketKind::Command) return PacketCheck::WrongKind;
  return detail::get_values(in + kHeaderBytes, h.joints, tau) ? PacketCheck::Ok : PacketCheck::NonFinite;
}

}  // namespace rt
}  // namespace fuzzyarm
