#include "slopenav/sim/recording.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <cstring>
#include <stdexcept>

namespace slopenav::sim {

namespace {

static_assert(std::endian::native == std::endian::little, "the log format is little-endian");

constexpr std::array<char, 8> kMagic{'S', 'N', 'L', 'I', 'D', 'A', 'R', '1'};
constexpr std::size_t kPointBytes = 20;

std::ofstream openForWriting(const std::filesystem::path& file, std::ios::openmode mode) {
  std::ofstream out(file, mode);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", file.string()));
  return out;
}

template <typename T>
void put(char*& cursor, T value) {
  std::memcpy(cursor, &value, sizeof(T));
  cursor += sizeof(T);
}

template <typename T>
T take(const char*& cursor) {
  T value;
  std::memcpy(&value, cursor, sizeof(T));
  cursor += sizeof(T);
  return value;
}

}  // namespace

LidarLogWriter::LidarLogWriter(const std::filesystem::path& file)
    : file_(file), out_(openForWriting(file, std::ios::binary)) {
  out_.write(kMagic.data(), kMagic.size());
}

void LidarLogWriter::write(const msgs::LidarFrame& frame) {
  std::vector<char> bytes(16 + frame.points.size() * kPointBytes);
  char* cursor = bytes.data();
  put<std::int64_t>(cursor, frame.timebase_ns);
  put<std::uint32_t>(cursor, frame.lidar_id);
  put<std::uint32_t>(cursor, static_cast<std::uint32_t>(frame.points.size()));
  for (const auto& p : frame.points) {
    put(cursor, p.x);
    put(cursor, p.y);
    put(cursor, p.z);
    put(cursor, p.offset_time_ns);
    put(cursor, p.reflectivity);
    put(cursor, p.tag);
    put(cursor, p.line);
    put<std::uint8_t>(cursor, 0);
  }
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw std::runtime_error(fmt::format("{}: write failed", file_.string()));
}

LidarLogReader::LidarLogReader(const std::filesystem::path& file) : file_(file), in_(file, std::ios::binary) {
  if (!in_) throw std::runtime_error(fmt::format("{}: cannot open", file.string()));
  std::array<char, 8> magic{};
  in_.read(magic.data(), magic.size());
  if (!in_ || magic != kMagic)
    throw std::runtime_error(fmt::format("{}: not a slopenav LiDAR log", file.string()));
}

std::optional<msgs::LidarFrame> LidarLogReader::next() {
  std::array<char, 16> header{};
  in_.read(header.data(), header.size());
  if (in_.gcount() == 0) return std::nullopt;
  if (in_.gcount() != static_cast<std::streamsize>(header.size())) {
    throw std::runtime_error(fmt::format("{}: truncated frame header", file_.string()));
  }
  const char* cursor = header.data();
  msgs::LidarFrame frame;
  frame.timebase_ns = take<std::int64_t>(cursor);
  frame.lidar_id = take<std::uint32_t>(cursor);
  const auto count = take<std::uint32_t>(cursor);
  std::vector<char> bytes(static_cast<std::size_t>(count) * kPointBytes);
  in_.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (in_.gcount() != static_cast<std::streamsize>(bytes.size())) {
    throw std::runtime_error(
        fmt::format("{}: truncated frame at time {} ns", file_.string(), frame.timebase_ns));
  }
  frame.points.resize(count);
  cursor = bytes.data();
  for (auto& p : frame.points) {
    p.x = take<float>(cursor);
    p.y = take<float>(cursor);
    p.z = take<float>(cursor);
    p.offset_time_ns = take<std::uint32_t>(cursor);
    p.reflectivity = take<std::uint8_t>(cursor);
    p.tag = take<std::uint8_t>(cursor);
    p.line = take<std::uint8_t>(cursor);
    take<std::uint8_t>(cursor);
  }
  return frame;
}

ImuLogWriter::ImuLogWriter(const std::filesystem::path& file, bool acceleration_in_g)
    : out_(openForWriting(file, std::ios::out)) {
  const char* unit = acceleration_in_g ? "g" : "m_s2";
  out_ << fmt::format("stamp_ns,gx_rad_s,gy_rad_s,gz_rad_s,ax_{0},ay_{0},az_{0}\n", unit);
}

void ImuLogWriter::write(const msgs::ImuSample& s) {
  const Vec3& g = s.angular_velocity;
  const Vec3& a = s.linear_acceleration;
  out_ << fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", s.stamp, g.x(), g.y(), g.z(), a.x(),
                      a.y(), a.z());
}

}  // namespace slopenav::sim
