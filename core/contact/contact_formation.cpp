#include "contact/contact_formation.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <tuple>

#include "io/input_error.h"

namespace catlas {

namespace {

using Entry = ContactFormation::Entry;

bool pcLess(const Entry& e, const PrincipalContact& pc) { return e.first < pc; }

}  // namespace

void ContactFormation::add(const PrincipalContact& pc, int n) {
  if (n < 1) throw std::invalid_argument("ContactFormation::add: count must be >= 1");
  auto it = std::lower_bound(entries_.begin(), entries_.end(), pc, pcLess);
  if (it != entries_.end() && it->first == pc)
    it->second += n;
  else
    entries_.insert(it, {pc, n});
}

void ContactFormation::remove(const PrincipalContact& pc, int n) {
  if (n < 1) throw std::invalid_argument("ContactFormation::remove: count must be >= 1");
  auto it = std::lower_bound(entries_.begin(), entries_.end(), pc, pcLess);
  if (it == entries_.end() || it->first != pc || it->second < n)
    throw std::invalid_argument("ContactFormation::remove: the CF holds fewer occurrences of the PC");
  it->second -= n;
  if (it->second == 0) entries_.erase(it);
}

void ContactFormation::removeAll(const PrincipalContact& pc) {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), pc, pcLess);
  if (it != entries_.end() && it->first == pc) entries_.erase(it);
}

int ContactFormation::count(const PrincipalContact& pc) const {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), pc, pcLess);
  return it != entries_.end() && it->first == pc ? it->second : 0;
}

int ContactFormation::card() const {
  int sum = 0;
  for (const Entry& e : entries_) sum += e.second;
  return sum;
}

std::vector<Entry> ContactFormation::entriesInTextOrder(const Object& a, const Object& b) const {
  auto key = [&](const Entry& e) {
    return std::make_tuple(a.elementName(e.first.a), std::string(toString(e.first.type)),
                           b.elementName(e.first.b));
  };
  std::vector<Entry> out = entries_;
  // Stable, so PCs that print alike (only if an object repeats a name) keep the stored order.
  std::stable_sort(out.begin(), out.end(), [&](const Entry& x, const Entry& y) { return key(x) < key(y); });
  return out;
}

std::string ContactFormation::text(const Object& a, const Object& b) const {
  std::string out = "{";
  bool first = true;
  for (const Entry& e : entriesInTextOrder(a, b)) {
    if (!first) out += ",";
    first = false;
    // Appended piece by piece: `"(" + std::string` trips GCC 12's false -Wrestrict warning.
    out += '(';
    out += pcText(e.first, a, b);
    out += ',';
    out += std::to_string(e.second);
    out += ')';
  }
  return out + "}";
}

namespace {

// Recursive-descent parser of  '{' [ entry { ',' entry } ] '}'  with
// entry = '(' nameA '-' type '-' nameB ',' count ')'. Positions in messages are 1-based.
class CfParser {
 public:
  CfParser(const std::string& text, const Object& a, const Object& b) : text_(text), a_(a), b_(b) {}

  ContactFormation parse() {
    expect('{', "'{' to open the CF");
    if (!peekIs('}')) {
      parseEntry();
      while (peekIs(',')) {
        ++pos_;
        parseEntry();
      }
    }
    expect('}', "',' or '}' after a PC");
    skipSpace();
    if (pos_ < text_.size()) fail("expected end of text after '}', " + found(), pos_);
    return cf_;
  }

 private:
  const std::string& text_;
  const Object& a_;
  const Object& b_;
  size_t pos_ = 0;
  ContactFormation cf_;

  [[noreturn]] void fail(const std::string& message, size_t at) const {
    throw InputError({"", 0, "CF", text_}, message + " (character " + std::to_string(at + 1) + ")");
  }

  std::string found() const {
    return pos_ < text_.size() ? "found '" + std::string(1, text_[pos_]) + "'" : "found end of text";
  }

  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  bool peekIs(char c) {
    skipSpace();
    return pos_ < text_.size() && text_[pos_] == c;
  }

  void expect(char c, const std::string& what) {
    if (!peekIs(c)) fail("expected " + what + ", " + found(), pos_);
    ++pos_;
  }

  // A run of characters up to whitespace or one of the stop characters.
  std::string token(const std::string& stops) {
    skipSpace();
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
           stops.find(text_[pos_]) == std::string::npos)
      ++pos_;
    return text_.substr(start, pos_ - start);
  }

  void parseEntry() {
    expect('(', "'(' to open a PC");
    const ElementRef ea = parseElement(true);
    expect('-', "'-' after the element of object A");
    const ContactType type = parseType();
    expect('-', "'-' after the contact type");
    const ElementRef eb = parseElement(false);
    expect(',', "',' before the PC's count");
    const int n = parseCount();
    expect(')', "')' to close the PC");
    cf_.add({ea, eb, type}, n);
  }

  // sideA: the first element of a PC belongs to A, the second to B.
  ElementRef parseElement(bool sideA) {
    const Object& own = sideA ? a_ : b_;
    const Object& other = sideA ? b_ : a_;
    const std::string ownRole = roleOf(own, sideA ? "A" : "B");
    skipSpace();
    const size_t at = pos_;
    const std::string name = token("{}(),-");
    if (name.empty()) fail("expected an element name of object " + ownRole + ", " + found(), at);
    if (auto r = own.findElement(name)) return *r;
    if (other.findElement(name))
      fail("'" + name + "' is an element of object " + roleOf(other, sideA ? "B" : "A") + ", but the " +
               (sideA ? "first" : "second") + " element of a PC must be one of object " + ownRole,
           at);
    fail("no element '" + name + "' in object " + ownRole, at);
  }

  // Objects loaded from files carry their role; fall back to the side for hand-built ones.
  static std::string roleOf(const Object& o, const char* fallback) { return o.role.empty() ? fallback : o.role; }

  ContactType parseType() {
    skipSpace();
    const size_t at = pos_;
    const std::string t = token("{}(),-");
    if (t.empty()) fail("expected a contact type P, L or PL, " + found(), at);
    if (auto type = parseContactType(t)) return *type;
    fail("unknown contact type '" + t + "' (expected P, L or PL)", at);
  }

  int parseCount() {
    skipSpace();
    const size_t at = pos_;
    const std::string n = token("{}(),");  // '-' kept, so "-1" is reported as a count, not as syntax
    if (n.empty()) fail("expected the PC's count (an integer >= 1), " + found(), at);
    const bool digits = std::all_of(n.begin(), n.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits) fail("the PC's count must be an integer >= 1, not '" + n + "'", at);
    const size_t firstNonZero = n.find_first_not_of('0');
    if (firstNonZero == std::string::npos) fail("the PC's count must be at least 1, not '" + n + "'", at);
    if (n.size() - firstNonZero > 9) fail("the PC's count '" + n + "' is too large", at);
    return std::stoi(n);
  }
};

}  // namespace

ContactFormation parseContactFormation(const std::string& text, const Object& a, const Object& b) {
  return CfParser(text, a, b).parse();
}

}  // namespace catlas
