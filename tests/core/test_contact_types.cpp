// Principal contacts and contact formations (Def. 3.1, 3.3): text form, canonical order,
// multiplicities and the CF parser's error messages.
#include <gtest/gtest.h>

#include <stdexcept>

#include "contact/contact_formation.h"
#include "contact/principal_contact.h"
#include "test_helpers.h"

namespace catlas {
namespace {

ElementRef ref(const Object& o, const std::string& name) {
  const auto r = o.findElement(name);
  if (!r) throw std::runtime_error("test setup: no element " + name + " in " + o.sourceFile);
  return *r;
}

PrincipalContact pc(const Scene& s, const std::string& a, ContactType t, const std::string& b) {
  return {ref(s.a, a), ref(s.b, b), t};
}

std::string roundTrip(const Scene& s, const std::string& text) {
  return parseContactFormation(text, s.a, s.b).text(s.a, s.b);
}

TEST(PrincipalContact, TypeNamesAndText) {
  EXPECT_STREQ(toString(ContactType::Point), "P");
  EXPECT_STREQ(toString(ContactType::Line), "L");
  EXPECT_STREQ(toString(ContactType::Plane), "PL");
  EXPECT_EQ(parseContactType("PL"), ContactType::Plane);
  EXPECT_EQ(parseContactType("pl"), std::nullopt);
  const Scene s = test::loadSample("example1");
  EXPECT_EQ(pcText(pc(s, "fA0", ContactType::Point, "fB0"), s.a, s.b), "fA0-P-fB0");
  EXPECT_EQ(pcText(pc(s, "eA0", ContactType::Plane, "eB1"), s.a, s.b), "eA0-PL-eB1");
}

TEST(PrincipalContact, IdentityAndOrder) {
  const Scene s = test::loadSample("example1");
  const PrincipalContact p = pc(s, "fA0", ContactType::Point, "fB0");
  EXPECT_EQ(p, pc(s, "fA0", ContactType::Point, "fB0"));
  EXPECT_NE(p, pc(s, "fA0", ContactType::Line, "fB0"));
  EXPECT_NE(p, pc(s, "fA1", ContactType::Point, "fB0"));
  EXPECT_LT(p, pc(s, "fA0", ContactType::Point, "fB1"));  // a, then b, then type
  EXPECT_LT(pc(s, "fA0", ContactType::Plane, "fB0"), pc(s, "fA0", ContactType::Point, "fB1"));
}

TEST(PrincipalContact, EdgeEdgeModeIsNotIdentity) {
  // Touch/cross (Sec. 3.2) is a property of the configuration; the PC and its text carry neither.
  const Scene s = test::loadSample("cube_on_slab");
  const PrincipalContact ee = pc(s, "eA0", ContactType::Point, "eB0");
  EXPECT_TRUE(isEdgeEdge(ee));
  EXPECT_FALSE(isEdgeEdge(pc(s, "eA0", ContactType::Line, "fB0")));
  EXPECT_EQ(pcText(ee, s.a, s.b), "eA0-P-eB0");
  EXPECT_STREQ(toString(EdgeEdgeMode::Touch), "touch");
  EXPECT_STREQ(toString(EdgeEdgeMode::Cross), "cross");
}

TEST(ContactFormation, SeedsOfEverySampleRoundTrip) {
  for (const char* name : {"example1", "example2", "example3", "cube_on_slab", "sphere_on_slab",
                           "cylinder_on_slab", "sphere_in_corner"}) {
    const Scene s = test::loadSample(name);
    ASSERT_FALSE(s.seeds.empty()) << name;
    for (const SeedSpec& seed : s.seeds) {
      const ContactFormation cf = parseContactFormation(seed.cf, s.a, s.b);
      EXPECT_EQ(cf.text(s.a, s.b), seed.cf) << name;
      EXPECT_EQ(parseContactFormation(cf.text(s.a, s.b), s.a, s.b), cf) << name;
    }
  }
}

TEST(ContactFormation, PaperSeedsHaveTheirCardinality) {
  const Scene e1 = test::loadSample("example1");
  const ContactFormation cf1 = parseContactFormation("{(fA0-P-fB0,1),(fA1-P-fB0,1)}", e1.a, e1.b);
  EXPECT_EQ(cf1.card(), 2);
  EXPECT_EQ(cf1.distinctCount(), 2);
  EXPECT_EQ(cf1.count(pc(e1, "fA1", ContactType::Point, "fB0")), 1);
  const Scene e3 = test::loadSample("example3");
  EXPECT_EQ(parseContactFormation(e3.seeds.at(0).cf, e3.a, e3.b).card(), 3);
}

TEST(ContactFormation, CanonicalOrderIndependentOfInputOrder) {
  const Scene s = test::loadSample("example1");
  const std::string canonical = "{(fA0-P-fB0,1),(fA1-P-fB0,1)}";
  const ContactFormation x = parseContactFormation("{(fA1-P-fB0,1),(fA0-P-fB0,1)}", s.a, s.b);
  const ContactFormation y = parseContactFormation(canonical, s.a, s.b);
  EXPECT_EQ(x, y);
  EXPECT_EQ(x.text(s.a, s.b), canonical);
  EXPECT_EQ(roundTrip(s, "{(fA1-P-fB0,1),(fA0-P-fB0,1)}"), canonical);

  ContactFormation built1, built2;
  built1.add(pc(s, "fA1", ContactType::Point, "fB0"));
  built1.add(pc(s, "fA0", ContactType::Point, "fB0"));
  built2.add(pc(s, "fA0", ContactType::Point, "fB0"));
  built2.add(pc(s, "fA1", ContactType::Point, "fB0"));
  EXPECT_EQ(built1, built2);
  EXPECT_EQ(built1.entries(), built2.entries());
  EXPECT_EQ(built1.text(s.a, s.b), canonical);
}

TEST(ContactFormation, PrintedOrderIsByNameThenTypeThenName) {
  const Scene cube = test::loadSample("cube_on_slab");
  // Element names compare as strings: 'e' < 'f' < 'v', and "eA10" < "eA2".
  EXPECT_EQ(roundTrip(cube, "{(vA0-P-fB0,1),(fA1-PL-fB0,1),(eA0-L-fB0,1)}"),
            "{(eA0-L-fB0,1),(fA1-PL-fB0,1),(vA0-P-fB0,1)}");
  EXPECT_EQ(roundTrip(cube, "{(eA2-L-fB0,1),(eA10-L-fB0,1)}"), "{(eA10-L-fB0,1),(eA2-L-fB0,1)}");
  // Same A element: the type text decides ("L" < "P" < "PL") before the B element.
  EXPECT_EQ(roundTrip(cube, "{(eA0-P-eB0,1),(eA0-L-eB1,1),(eA0-L-eB0,1)}"),
            "{(eA0-L-eB0,1),(eA0-L-eB1,1),(eA0-P-eB0,1)}");
  const Scene cyl = test::loadSample("cylinder_on_slab");
  EXPECT_EQ(roundTrip(cyl, "{(eA0-PL-fB0,1),(eA0-P-fB0,1)}"), "{(eA0-P-fB0,1),(eA0-PL-fB0,1)}");
}

TEST(ContactFormation, Multiplicity) {
  const Scene s = test::loadSample("example2");
  const PrincipalContact p = pc(s, "fA0", ContactType::Point, "fB0");
  const ContactFormation seed = parseContactFormation("{(fA0-P-fB0,2)}", s.a, s.b);
  EXPECT_EQ(seed.card(), 2);
  EXPECT_EQ(seed.distinctCount(), 1);
  EXPECT_EQ(seed.count(p), 2);
  // The same PC listed twice adds up: two separate regions of one pair.
  const ContactFormation twice = parseContactFormation("{(fA0-P-fB0,1),(fA0-P-fB0,1)}", s.a, s.b);
  EXPECT_EQ(twice.card(), 2);
  EXPECT_EQ(twice.text(s.a, s.b), "{(fA0-P-fB0,2)}");
  EXPECT_EQ(twice, seed);
  EXPECT_EQ(roundTrip(s, "{(fA0-P-fB0,2),(fA0-P-fB0,3)}"), "{(fA0-P-fB0,5)}");
}

TEST(ContactFormation, AddRemoveCount) {
  const Scene s = test::loadSample("example2");
  const PrincipalContact p = pc(s, "fA0", ContactType::Point, "fB0");
  const PrincipalContact q = pc(s, "eA1", ContactType::Line, "fB1");
  ContactFormation cf;
  EXPECT_TRUE(cf.empty());
  EXPECT_EQ(cf.card(), 0);
  EXPECT_EQ(cf.text(s.a, s.b), "{}");
  cf.add(p, 2);
  cf.add(q);
  EXPECT_EQ(cf.card(), 3);
  EXPECT_EQ(cf.text(s.a, s.b), "{(eA1-L-fB1,1),(fA0-P-fB0,2)}");
  cf.remove(p);
  EXPECT_EQ(cf.count(p), 1);
  EXPECT_THROW(cf.remove(p, 2), std::invalid_argument);  // only one left
  EXPECT_THROW(cf.add(p, 0), std::invalid_argument);
  cf.remove(p);
  EXPECT_FALSE(cf.contains(p));
  EXPECT_EQ(cf.distinctCount(), 1);
  cf.removeAll(q);
  EXPECT_TRUE(cf.empty());
  EXPECT_EQ(cf, ContactFormation());
  EXPECT_THROW(cf.remove(q), std::invalid_argument);
}

TEST(ContactFormation, OrderingIsTotal) {
  const Scene s = test::loadSample("example1");
  const ContactFormation one = parseContactFormation("{(fA0-P-fB0,1)}", s.a, s.b);
  const ContactFormation two = parseContactFormation("{(fA0-P-fB0,2)}", s.a, s.b);
  const ContactFormation other = parseContactFormation("{(fA1-P-fB0,1)}", s.a, s.b);
  EXPECT_LT(ContactFormation(), one);
  EXPECT_LT(one, two);
  EXPECT_TRUE(one < other || other < one);
  EXPECT_FALSE(one < one);
}

TEST(ContactFormation, EmptyAndWhitespace) {
  const Scene s = test::loadSample("example1");
  EXPECT_TRUE(parseContactFormation("{}", s.a, s.b).empty());
  EXPECT_TRUE(parseContactFormation("  {\n }\t", s.a, s.b).empty());
  EXPECT_EQ(roundTrip(s, " { ( fA1 - P - fB0 , 1 ) ,\n ( fA0-P-fB0,1 ) } \n"), "{(fA0-P-fB0,1),(fA1-P-fB0,1)}");
  EXPECT_EQ(roundTrip(s, "{(fA0-P-fB0, 007)}"), "{(fA0-P-fB0,7)}");
}

// Parses text against Example 1's objects; expects an InputError located at the CF whose message
// contains `part`, and returns the message.
std::string parseError(const std::string& text, const std::string& part) {
  static const Scene s = test::loadSample("example1");  // loaded once: many cases share it
  try {
    parseContactFormation(text, s.a, s.b);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "");
    EXPECT_EQ(e.where().line, 0);
    EXPECT_EQ(e.where().element, "CF");
    EXPECT_EQ(e.where().formula, text);
    EXPECT_NE(e.message().find(part), std::string::npos) << "message: " << e.message();
    const std::string shown = text.empty() ? "CF: " : "CF: '" + text + "': ";  // empty formula is left out
    EXPECT_EQ(std::string(e.what()).rfind(shown, 0), 0u) << e.what();
    return e.message();
  }
  return "";
}

TEST(ContactFormationParser, MalformedSyntaxSaysWhatAndWhere) {
  parseError("", "expected '{' to open the CF, found end of text (character 1)");
  parseError("(fA0-P-fB0,1)", "expected '{' to open the CF, found '(' (character 1)");
  parseError("{fA0-P-fB0,1}", "expected '(' to open a PC, found 'f' (character 2)");
  parseError("{(fA0 P-fB0,1)}", "expected '-' after the element of object A, found 'P' (character 7)");
  parseError("{(fA0-P fB0,1)}", "expected '-' after the contact type, found 'f' (character 9)");
  parseError("{(fA0-P-fB0 1)}", "expected ',' before the PC's count, found '1' (character 13)");
  parseError("{(fA0-P-fB0,1}", "expected ')' to close the PC, found '}' (character 14)");
  parseError("{(fA0-P-fB0,1)", "expected ',' or '}' after a PC, found end of text (character 15)");
  parseError("{(fA0-P-fB0,1)(fA1-P-fB0,1)}", "expected ',' or '}' after a PC, found '(' (character 15)");
  parseError("{(fA0-P-fB0,1),}", "expected '(' to open a PC, found '}' (character 16)");
  parseError("{(fA0-P-fB0,1)} x", "expected end of text after '}', found 'x' (character 17)");
  parseError("{(-P-fB0,1)}", "expected an element name of object A, found '-' (character 3)");
  parseError("{(fA0-P-,1)}", "expected an element name of object B, found ',' (character 9)");
}

TEST(ContactFormationParser, UnknownElementNamesTheObject) {
  parseError("{(fA9-P-fB0,1)}", "no element 'fA9' in object A (character 3)");
  parseError("{(fA0-P-fB9,1)}", "no element 'fB9' in object B (character 9)");
  parseError("{(fA0-P-fB0,1),(eA0-P-vB0,1)}", "no element 'vB0' in object B");
}

TEST(ContactFormationParser, ElementOnTheWrongSide) {
  parseError("{(fB0-P-fA0,1)}",
             "'fB0' is an element of object B, but the first element of a PC must be one of object A");
  parseError("{(fA0-P-fA1,1)}",
             "'fA1' is an element of object A, but the second element of a PC must be one of object B");
}

TEST(ContactFormationParser, UnknownContactType) {
  parseError("{(fA0-X-fB0,1)}", "unknown contact type 'X' (expected P, L or PL) (character 7)");
  parseError("{(fA0-p-fB0,1)}", "unknown contact type 'p'");
  parseError("{(fA0-PLL-fB0,1)}", "unknown contact type 'PLL'");
  parseError("{(fA0--fB0,1)}", "expected a contact type P, L or PL, found '-' (character 7)");
}

TEST(ContactFormationParser, BadCount) {
  parseError("{(fA0-P-fB0,0)}", "the PC's count must be at least 1, not '0' (character 13)");
  parseError("{(fA0-P-fB0,00)}", "must be at least 1, not '00'");
  parseError("{(fA0-P-fB0,-1)}", "the PC's count must be an integer >= 1, not '-1'");
  parseError("{(fA0-P-fB0,1.5)}", "must be an integer >= 1, not '1.5'");
  parseError("{(fA0-P-fB0,two)}", "must be an integer >= 1, not 'two'");
  parseError("{(fA0-P-fB0,)}", "expected the PC's count (an integer >= 1), found ')' (character 13)");
  parseError("{(fA0-P-fB0,12345678901)}", "the PC's count '12345678901' is too large");
}

}  // namespace
}  // namespace catlas
