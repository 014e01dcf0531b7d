#include "roughsphere/batch/run_batch.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "roughsphere/model/parallel_for.hpp"

namespace roughsphere::batch {

namespace {

/// Reads lines from a stream in large blocks (fast also on a synchronised std::cin).
class LineReader {
 public:
  explicit LineReader(std::istream& in) : in_(in) {}

  /// The next line without its '\n'; false at the end.
  bool next(std::string& line) {
    line.clear();
    for (;;) {
      if (pos_ == end_ && !fill()) return !line.empty();
      const char* start = buffer_.data() + pos_;
      const char* stop = buffer_.data() + end_;
      const char* nl = static_cast<const char*>(std::memchr(start, '\n', static_cast<std::size_t>(stop - start)));
      if (nl) {
        line.append(start, nl);
        pos_ += static_cast<std::size_t>(nl - start) + 1;
        return true;
      }
      line.append(start, stop);
      pos_ = end_;
    }
  }

 private:
  bool fill() {
    if (!in_) return false;
    in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    end_ = static_cast<std::size_t>(in_.gcount());
    pos_ = 0;
    return end_ > 0;
  }
  std::istream& in_;
  std::vector<char> buffer_ = std::vector<char>(std::size_t{1} << 20);
  std::size_t pos_ = 0, end_ = 0;
};

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

BatchCounts run_batch(std::istream& in, const BatchSettings& s, const std::function<void(std::string_view)>& write,
                      const std::function<void(std::size_t, const std::string&)>& bad_row) {
  LineReader reader(in);
  std::string header;
  if (!reader.next(header)) throw std::invalid_argument("line 1: no header (an empty table)");
  if (header.size() >= 3 && header.compare(0, 3, "\xEF\xBB\xBF") == 0) header.erase(0, 3);  // a UTF-8 BOM
  std::vector<Column> columns;
  try {
    columns = parse_header(header, s.fixed);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("line 1: ") + e.what());
  }
  write(output_header(s.format));

  BatchCounts counts;
  const std::size_t chunk = std::max<std::size_t>(1, s.chunk_rows);
  std::vector<std::string> lines(chunk);
  std::vector<std::size_t> line_numbers(chunk);
  std::vector<RowResult> results(chunk);
  // Each worker takes blocks of rows (one atomic increment per block, not per row) and formats
  // its rows into the block's text, so output is assembled in order without a lock.
  constexpr std::size_t block = 256;
  std::vector<std::string> block_text((chunk + block - 1) / block);
  std::size_t line_number = 1;
  std::string line;
  bool more = true;
  while (more && !counts.stopped) {
    std::size_t n = 0;
    while (n < chunk && (more = reader.next(line))) {
      ++line_number;
      if (blank(line)) continue;
      lines[n].swap(line);
      line_numbers[n++] = line_number;
    }
    if (n == 0) break;
    const std::size_t blocks = (n + block - 1) / block;
    parallel_for(blocks, s.threads, [&](std::size_t b) {
      std::vector<std::string_view> cells;
      std::string& text = block_text[b];
      text.clear();
      for (std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i) {
        RowResult& r = results[i];
        split_cells(lines[i], cells);
        try {
          r = solve_row(parse_row(columns, cells, s.fixed), line_numbers[i], s.default_model);
        } catch (const std::invalid_argument& e) {  // a cell that is not a number, a wrong count
          r = RowResult{};
          r.line = line_numbers[i];
          r.status = "bad_input";
          r.model = s.fixed.model.value_or(s.default_model);
          r.message = e.what();
        }
        append_row(r, s.format, text);
      }
    });
    // In order: count, report bad rows, write; with --strict stop before the first bad row.
    for (std::size_t b = 0; b < blocks && !counts.stopped; ++b) {
      const std::size_t first = b * block, last = std::min(n, (b + 1) * block);
      std::size_t written_to = last;
      for (std::size_t i = first; i < last; ++i) {
        const RowResult& r = results[i];
        if (r.bad_input()) {
          ++counts.bad_input;
          bad_row(r.line, r.message);
          if (s.strict) {
            counts.stopped = true;
            written_to = i;
            break;
          }
        } else if (r.converged()) {
          ++counts.converged;
        } else {
          ++counts.model_failed;
        }
        ++counts.rows;
      }
      if (written_to == last) {
        write(block_text[b]);
      } else {  // the rows before the bad one: re-format just those
        std::string text;
        for (std::size_t i = first; i < written_to; ++i) append_row(results[i], s.format, text);
        write(text);
        ++counts.rows;  // the bad row was read
      }
    }
  }
  return counts;
}

}  // namespace roughsphere::batch
