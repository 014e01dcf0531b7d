#include "roughsphere/scenes/toml_subset.hpp"

#include <charconv>
#include <cstdint>
#include <algorithm>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "roughsphere/datasets/toml_guard.hpp"

namespace roughsphere::scenes {

namespace {

/// The lines of a value and of everything in it, in the shape of the value: recorded by address
/// once the value is in a table of the document, where it no longer moves.
struct Lines {
  std::size_t line = 0;
  std::vector<Lines> items;                              ///< an array's elements
  std::vector<std::pair<std::string, Lines>> members;    ///< an inline table's values
};

struct NotInSubset {};  ///< thrown inside the parser; parse_toml_subset returns nullopt

// Every toml::value is built in place: toml11 3.7.1's basic_value(const table_type&) and
// basic_value(const array_type&) copy (there are no rvalue overloads), and its move constructor
// is not noexcept, so a growing std::vector<toml::value> copies its elements; only moving a
// whole toml::value moves (its array or table stays where it is on the heap).
class SubsetParser {
 public:
  explicit SubsetParser(std::string_view text) : text_(text) {}

  TomlDocument parse() {
    doc_.lines.reserve(std::size_t(std::count(text_.begin(), text_.end(), '\n')) + 1);  // about a value a line
    doc_.root = toml::value(toml::table{});
    toml::table& root = doc_.root.as_table();
    toml::table* table = &root;
    while (true) {
      skip_blanks();
      if (at_end()) break;
      if (peek() == '[') table = header(root);
      else if (peek() != '#' && peek() != '\n' && peek() != '\r') key_value(*table, nullptr);
      end_of_line();
    }
    for (auto& [name, tables] : arrays_of_tables_) {
      toml::value& array = root.at(name);
      doc_.add_line(array, tables.front().line);
      toml::array& values = array.as_array();
      values.reserve(tables.size());  // no reallocation: the recorded addresses stay
      for (HeaderTable& t : tables) {
        values.push_back(std::move(t.value));
        doc_.add_line(values.back(), t.line);
      }
    }
    doc_.sort_lines();
    return std::move(doc_);
  }

 private:
  struct HeaderTable {
    toml::value value;  ///< a table
    std::size_t line;   ///< of its [[name]] header
  };

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  TomlDocument doc_;
  /// The tables of each [[name]], in a deque (its elements never move) until the end.
  std::map<std::string, std::deque<HeaderTable>> arrays_of_tables_;

  [[noreturn]] static void refuse() { throw NotInSubset{}; }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }
  static bool is_control(char ch) {
    const auto byte = static_cast<unsigned char>(ch);
    return (byte < 0x20 && ch != '\t') || byte == 0x7F;
  }
  void expect(char ch) {
    if (peek() != ch) refuse();
    ++pos_;
  }
  void skip_blanks() {
    while (peek() == ' ' || peek() == '\t') ++pos_;
  }
  void skip_comment() {
    if (peek() != '#') return;
    for (; !at_end() && text_[pos_] != '\n'; ++pos_)
      if (is_control(text_[pos_]) && !(text_[pos_] == '\r' && peek(1) == '\n')) refuse();
  }
  bool newline() {
    if (peek() == '\r' && peek(1) == '\n') ++pos_;
    if (peek() != '\n') return false;
    ++pos_;
    ++line_;
    return true;
  }
  /// Blanks, a comment, then a newline or the end of the text.
  void end_of_line() {
    skip_blanks();
    skip_comment();
    if (!at_end() && !newline()) refuse();
  }
  /// Inside an array: blanks, comments and newlines.
  void skip_space() {
    do {
      skip_blanks();
      skip_comment();
    } while (newline());
  }

  std::string bare_key() {
    const std::size_t start = pos_;
    while ((peek() >= 'A' && peek() <= 'Z') || (peek() >= 'a' && peek() <= 'z') || (peek() >= '0' && peek() <= '9') ||
           peek() == '_' || peek() == '-')
      ++pos_;
    if (pos_ == start) refuse();
    return std::string(text_.substr(start, pos_ - start));
  }

  /// [name] or [[name]], top level only: the table to fill next.
  toml::table* header(toml::table& root) {
    const std::size_t line = line_;
    ++pos_;
    const bool array = peek() == '[';
    if (array) ++pos_;
    skip_blanks();
    const std::string name = bare_key();
    skip_blanks();
    expect(']');
    if (array) expect(']');
    const auto it = root.find(name);
    if (!array) {
      if (it != root.end()) refuse();
      toml::value& t = root.emplace(name, toml::value(toml::table{})).first->second;
      doc_.add_line(t, line);
      return &t.as_table();
    }
    if (it == root.end()) root.emplace(name, toml::value(toml::array{}));  // filled by parse()
    else if (arrays_of_tables_.count(name) == 0) refuse();
    std::deque<HeaderTable>& tables = arrays_of_tables_[name];
    tables.push_back({toml::value(toml::table{}), line});
    return &tables.back().value.as_table();
  }

  /// key = value into `table`: a table of the document (`nested` null: the lines are recorded
  /// now) or an inline table being read (into `nested`, recorded with the value holding it).
  void key_value(toml::table& table, Lines* nested) {
    std::string key = bare_key();
    skip_blanks();
    expect('=');
    skip_blanks();
    Lines value_lines;
    toml::value v = value(value_lines);
    const auto [it, inserted] = table.emplace(std::move(key), std::move(v));
    if (!inserted) refuse();  // a duplicate key: toml11 says so
    if (nested) nested->members.emplace_back(it->first, std::move(value_lines));
    else record(it->second, value_lines);
  }

  toml::value value(Lines& lines) {
    lines.line = line_;
    const char ch = peek();
    if (ch == '"') return toml::value(basic_string());
    if (ch == '[') return array(lines);
    if (ch == '{') return inline_table(lines);
    if (text_.substr(pos_, 4) == "true") return pos_ += 4, toml::value(true);
    if (text_.substr(pos_, 5) == "false") return pos_ += 5, toml::value(false);
    return number();
  }

  std::string basic_string() {
    ++pos_;
    if (peek() == '"' && peek(1) == '"') refuse();  // """multi-line""": toml11's
    std::string s;
    while (true) {
      if (at_end()) refuse();
      const char ch = text_[pos_++];
      if (ch == '"') return s;
      if (is_control(ch)) refuse();
      if (ch != '\\') {
        s += ch;
        continue;
      }
      const char e = peek();
      ++pos_;
      switch (e) {
        case 'b': s += '\b'; break;
        case 't': s += '\t'; break;
        case 'n': s += '\n'; break;
        case 'f': s += '\f'; break;
        case 'r': s += '\r'; break;
        case '"': s += '"'; break;
        case '\\': s += '\\'; break;
        case 'u': append_utf8(s, hex(4)); break;
        case 'U': append_utf8(s, hex(8)); break;
        default: refuse();
      }
    }
  }

  std::uint32_t hex(std::size_t digits) {
    std::uint32_t code = 0;
    const auto first = text_.data() + pos_;
    if (pos_ + digits > text_.size()) refuse();
    const auto [end, error] = std::from_chars(first, first + digits, code, 16);
    if (error != std::errc() || end != first + digits) refuse();
    pos_ += digits;
    return code;
  }

  static void append_utf8(std::string& s, std::uint32_t code) {
    if (code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) refuse();  // not a Unicode scalar value
    if (code < 0x80) {
      s += char(code);
    } else if (code < 0x800) {
      s += char(0xC0 | (code >> 6));
      s += char(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      s += char(0xE0 | (code >> 12));
      s += char(0x80 | ((code >> 6) & 0x3F));
      s += char(0x80 | (code & 0x3F));
    } else {
      s += char(0xF0 | (code >> 18));
      s += char(0x80 | ((code >> 12) & 0x3F));
      s += char(0x80 | ((code >> 6) & 0x3F));
      s += char(0x80 | (code & 0x3F));
    }
  }

  /// Decimal only: [+-](0|[1-9][0-9]*) then, for a float, .[0-9]+ and/or [eE][+-][0-9]+.
  toml::value number() {
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t from = pos_;
      while (peek() >= '0' && peek() <= '9') ++pos_;
      return pos_ - from;
    };
    if (peek() == '+' || peek() == '-') ++pos_;
    const std::size_t int_start = pos_;
    const std::size_t int_digits = digits();
    if (int_digits == 0 || (int_digits > 1 && text_[int_start] == '0')) refuse();
    bool is_float = false;
    if (peek() == '.') {
      ++pos_;
      if (digits() == 0) refuse();
      is_float = true;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (digits() == 0) refuse();
      is_float = true;
    }
    // from_chars takes no leading '+'.
    const char* first = text_.data() + start + (text_[start] == '+' ? 1 : 0);
    const char* last = text_.data() + pos_;
    if (is_float) {
      double x = 0.0;
      const auto [end, error] = std::from_chars(first, last, x);
      if (error != std::errc() || end != last) refuse();  // out of range: toml11 decides
      return toml::value(x);
    }
    std::int64_t n = 0;
    const auto [end, error] = std::from_chars(first, last, n);
    if (error != std::errc() || end != last) refuse();
    return toml::value(n);
  }

  toml::value array(Lines& lines) {
    ++pos_;
    toml::value result(toml::array{});
    toml::array& items = result.as_array();
    while (true) {
      skip_space();
      if (peek() == ']') break;
      Lines item_lines;
      items.push_back(value(item_lines));
      if (items.back().type() != items.front().type()) refuse();  // mixed types: toml11 decides
      lines.items.push_back(std::move(item_lines));
      skip_space();
      if (peek() != ',') break;
      ++pos_;
    }
    expect(']');
    return result;
  }

  toml::value inline_table(Lines& lines) {
    ++pos_;
    toml::value result(toml::table{});
    skip_blanks();
    if (peek() != '}') {
      while (true) {
        skip_blanks();
        key_value(result.as_table(), &lines);
        skip_blanks();
        if (peek() != ',') break;
        ++pos_;
      }
    }
    expect('}');
    return result;
  }

  /// The lines of `v` and everything in it, now that it is at its final address.
  void record(const toml::value& v, const Lines& lines) {
    doc_.add_line(v, lines.line);
    for (std::size_t i = 0; i < lines.items.size(); ++i) record(v.as_array()[i], lines.items[i]);
    for (const auto& [key, member] : lines.members) record(v.as_table().at(key), member);
  }
};
}  // namespace

std::optional<TomlDocument> parse_toml_subset(std::string_view text) {
  if (datasets::toml_guard_problem(text)) return std::nullopt;  // toml11's path refuses it
  try {
    return SubsetParser(text).parse();
  } catch (const NotInSubset&) {
    return std::nullopt;
  }
}

}  // namespace roughsphere::scenes
