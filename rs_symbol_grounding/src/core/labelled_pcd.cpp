#include "rs_symbol_grounding/labelled_pcd.hpp"

#include <pcl/io/pcd_io.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rs_symbol_grounding {

namespace {

// PCL's reader trusts its header: a size or count it cannot use (a huge COUNT, a SIZE of 3,
// more POINTS than the body holds) ends in a crash or in an exception of the standard
// library. The header is therefore read here first, each field bounded, and the body's
// length checked against it; only a file that passes goes to PCL.
constexpr int kMaxHeaderLines = 64;
constexpr std::size_t kMaxFields = 64;
constexpr long kMaxCount = 1024;
constexpr long kMaxPoints = 50'000'000;

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + ": not a readable PCD file (" + what + ")");
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

long number(const std::string& path, const std::string& field, const std::string& word, long low,
            long high) {
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(word, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != word.size() || value < low || value > high)
    refuse(path, field + " '" + word.substr(0, 20) + "' is not a whole number within " +
                     std::to_string(low) + ".." + std::to_string(high));
  return value;
}

// What the header says, once checked: the fields' names, sizes in bytes, types and counts.
struct Header {
  std::vector<std::string> fields, types;
  std::vector<long> sizes, counts;
  long width = 0, height = 0, points = 0, point_bytes = 0;
  std::string data;
  std::streamoff body_start = 0;
};

Header checkHeader(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::invalid_argument(path + ": cannot be opened");
  std::vector<std::string> fields, sizes, types, counts;
  long width = -1, height = 1, points = -1;
  std::string data;
  std::string line;
  for (int n = 0; n < kMaxHeaderLines && data.empty() && std::getline(file, line); ++n) {
    const auto w = words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::vector<std::string> rest(w.begin() + 1, w.end());
    if (w[0] == "FIELDS")
      fields = rest;
    else if (w[0] == "SIZE")
      sizes = rest;
    else if (w[0] == "TYPE")
      types = rest;
    else if (w[0] == "COUNT")
      counts = rest;
    else if (w[0] == "WIDTH" && rest.size() == 1)
      width = number(path, "WIDTH", rest[0], 1, kMaxPoints);
    else if (w[0] == "HEIGHT" && rest.size() == 1)
      height = number(path, "HEIGHT", rest[0], 1, kMaxPoints);
    else if (w[0] == "POINTS" && rest.size() == 1)
      points = number(path, "POINTS", rest[0], 1, kMaxPoints);
    else if (w[0] == "DATA" && rest.size() == 1)
      data = rest[0];
    else if (w[0] != "VERSION" && w[0] != "VIEWPOINT")
      refuse(path, "unknown header line '" + w[0].substr(0, 20) + "'");
  }
  if (data.empty())
    refuse(path, "no DATA line within the first " + std::to_string(kMaxHeaderLines) + " lines");
  if (data != "ascii" && data != "binary" && data != "binary_compressed")
    refuse(path, "DATA '" + data.substr(0, 20) + "' is none of ascii, binary, binary_compressed");
  if (fields.empty() || fields.size() > kMaxFields)
    refuse(path, "FIELDS names 1.." + std::to_string(kMaxFields) + " fields");
  if (counts.empty()) counts.assign(fields.size(), "1");
  if (sizes.size() != fields.size() || types.size() != fields.size() ||
      counts.size() != fields.size())
    refuse(path, "SIZE, TYPE and COUNT do not name one value per field");
  if (width < 0 || points < 0) refuse(path, "no WIDTH or no POINTS");
  if (width * height != points)
    refuse(path, "WIDTH x HEIGHT (" + std::to_string(width) + " x " + std::to_string(height) +
                     ") is not POINTS (" + std::to_string(points) + ")");
  Header header;
  header.fields = fields;
  header.types = types;
  header.width = width;
  header.height = height;
  header.points = points;
  header.data = data;
  long point_bytes = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const long size = number(path, "SIZE", sizes[i], 1, 8);
    header.sizes.push_back(size);
    header.counts.push_back(number(path, "COUNT", counts[i], 1, kMaxCount));
    if (size != 1 && size != 2 && size != 4 && size != 8)
      refuse(path, "SIZE '" + sizes[i] + "' is not 1, 2, 4 or 8 bytes");
    if (types[i] != "F" && types[i] != "I" && types[i] != "U")
      refuse(path, "TYPE '" + types[i].substr(0, 20) + "' is none of F, I, U");
    if (types[i] == "F" && size < 4)
      refuse(path, "a TYPE F field of " + sizes[i] + " bytes, not 4 or 8");
    point_bytes += size * number(path, "COUNT", counts[i], 1, kMaxCount);
  }
  // What follows the DATA line (getline stopped there; a body PCL reads as text has no end
  // mark, so its length is all that is checked).
  const std::streamoff body_start = static_cast<std::streamoff>(file.tellg());
  file.seekg(0, std::ios::end);
  const std::streamoff end = static_cast<std::streamoff>(file.tellg());
  const std::streamoff body = body_start < 0 || end < body_start ? 0 : end - body_start;
  if (data == "binary" && body < static_cast<std::streamoff>(points * point_bytes))
    refuse(path, "a binary body of " + std::to_string(body) + " bytes for " +
                     std::to_string(points) + " points of " + std::to_string(point_bytes));
  if (data == "ascii") {
    // PCL's text reader misreads lines it cannot parse (seen: a read past its buffer under
    // AddressSanitizer): every point is one line of as many numbers as the fields count.
    file.clear();
    file.seekg(body_start);
    long values = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) values += std::stol(counts[i]);
    long lines = 0;
    for (std::string text; lines < points && std::getline(file, text);) {
      const auto numbers = words(text);
      if (numbers.empty()) continue;
      if (static_cast<long>(numbers.size()) != values)
        refuse(path, "point " + std::to_string(lines) + " has " + std::to_string(numbers.size()) +
                         " values, not " + std::to_string(values));
      for (const auto& value : numbers) {
        char* end = nullptr;
        std::strtod(value.c_str(), &end);
        if (end == value.c_str() || *end != '\0')
          refuse(path, "point " + std::to_string(lines) + " holds '" + value.substr(0, 20) +
                           "', which is no number");
      }
      ++lines;
    }
    if (lines < points)
      refuse(path, std::to_string(lines) + " points of text for POINTS " + std::to_string(points));
  }
  if (data == "binary_compressed") {
    std::uint32_t sizes_of[2] = {0, 0};  // compressed, uncompressed
    file.seekg(body_start);
    if (body < 8 || !file.read(reinterpret_cast<char*>(sizes_of), sizeof sizes_of))
      refuse(path, "a compressed body without its sizes");
    if (sizes_of[0] > static_cast<std::uint64_t>(body) - 8 ||
        sizes_of[1] != static_cast<std::uint64_t>(points * point_bytes))
      refuse(path, "compressed sizes that do not match the body and the header");
  }
  header.point_bytes = point_bytes;
  header.body_start = body_start;
  return header;
}

// One value of a binary body as a double, from its bytes by its type and size.
double valueAt(const char* at, const std::string& type, long size) {
  if (type == "F") {
    if (size == 4) {
      float value;
      std::memcpy(&value, at, 4);
      return value;
    }
    double value;
    std::memcpy(&value, at, 8);
    return value;
  }
  std::uint64_t bits = 0;
  std::memcpy(&bits, at, static_cast<std::size_t>(size));  // little-endian, as PCL writes
  if (type == "I" && size < 8 && (bits >> (8 * size - 1)) & 1) bits |= ~0ULL << (8 * size);
  return type == "I" ? static_cast<double>(static_cast<std::int64_t>(bits))
                     : static_cast<double>(bits);
}

// A binary body read here rather than by PCL, whose binary reader misread a body it was
// given with a header like this one (seen: a write past its buffer under AddressSanitizer).
LabelledCloud::Ptr readBinary(const std::string& path, const Header& header) {
  struct Field {
    long offset = -1, size = 0;
    std::string type;
  };
  Field x, y, z, colour, label;
  long offset = 0;
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    const Field field{offset, header.sizes[i], header.types[i]};
    const std::string& name = header.fields[i];
    if (name == "x") x = field;
    if (name == "y") y = field;
    if (name == "z") z = field;
    if (name == "rgb" || name == "rgba") colour = field;
    if (name == "label") label = field;
    offset += header.sizes[i] * header.counts[i];
  }
  for (const auto& [name, field] : {std::pair<const char*, const Field&>{"x", x},
                                    {"y", y},
                                    {"z", z},
                                    {"rgb or rgba", colour},
                                    {"label", label}})
    if (field.offset < 0) refuse(path, std::string("no field ") + name);
  if (colour.size != 4) refuse(path, "a colour field of 4 bytes");
  std::ifstream file(path, std::ios::binary);
  file.seekg(header.body_start);
  std::vector<char> body(static_cast<std::size_t>(header.points * header.point_bytes));
  if (!file.read(body.data(), static_cast<std::streamsize>(body.size())))
    refuse(path, "a binary body shorter than the header says");
  auto cloud = LabelledCloud::Ptr(new LabelledCloud);
  cloud->resize(static_cast<std::size_t>(header.points));
  cloud->width = static_cast<std::uint32_t>(header.width);
  cloud->height = static_cast<std::uint32_t>(header.height);
  cloud->is_dense = false;
  for (long n = 0; n < header.points; ++n) {
    const char* point = body.data() + n * header.point_bytes;
    auto& p = (*cloud)[static_cast<std::size_t>(n)];
    p.x = static_cast<float>(valueAt(point + x.offset, x.type, x.size));
    p.y = static_cast<float>(valueAt(point + y.offset, y.type, y.size));
    p.z = static_cast<float>(valueAt(point + z.offset, z.type, z.size));
    std::memcpy(&p.rgba, point + colour.offset, 4);
    p.label = static_cast<std::uint32_t>(valueAt(point + label.offset, label.type, label.size));
  }
  return cloud;
}

}  // namespace

LabelledCloud::Ptr loadLabelledPcd(const std::string& path) {
  const Header header = checkHeader(path);
  if (header.data == "binary") return readBinary(path, header);
  auto cloud = LabelledCloud::Ptr(new LabelledCloud);
  pcl::PCDReader reader;
  try {
    if (reader.read(path, *cloud) != 0) refuse(path, "PCL could not read it");
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& error) {
    refuse(path, error.what());
  }
  if (cloud->empty()) throw std::invalid_argument(path + ": a cloud without points");
  return cloud;
}

}  // namespace rs_symbol_grounding
