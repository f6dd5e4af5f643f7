// The document emitter (document_writer.hpp): one document in YAML, JSON and text, numbers in
// shortest round-trip form, strings escaped once for both JSON and YAML.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "tiltsim/io/document_writer.hpp"

using namespace tiltsim;

namespace {

Document sample() {
  Document inner = {
      {"speeds", DocumentValue::of(std::vector<double>{620.5, -0.0, 1e-7}), "rad/s"},
      {"ok", DocumentValue::boolean(false), ""},
  };
  return {
      {"name", DocumentValue::of(std::string("a \"b\"\n")), ""},
      {"x", DocumentValue::of(0.1), "m"},
      {"none", DocumentValue::null(), "not applicable"},
      {"inner", DocumentValue::of(std::move(inner)), "nested"},
      {"last", DocumentValue::of(3.0), ""},
  };
}

}  // namespace

TEST_CASE("YAML: one key a line, comments after the value, maps nested by two spaces",
          "[document]") {
  CHECK(render_document(sample(), DocumentFormat::kYaml) ==
        "name: \"a \\\"b\\\"\\n\"\n"
        "x: 0.1  # m\n"
        "none: null  # not applicable\n"
        "inner:  # nested\n"
        "  speeds: [620.5, 0, 1e-07]  # rad/s\n"
        "  ok: false\n"
        "last: 3\n");
}

TEST_CASE("JSON: the same values, no comments, two spaces per level", "[document]") {
  CHECK(render_document(sample(), DocumentFormat::kJson) ==
        "{\n"
        "  \"name\": \"a \\\"b\\\"\\n\",\n"
        "  \"x\": 0.1,\n"
        "  \"none\": null,\n"
        "  \"inner\": {\n"
        "    \"speeds\": [620.5, 0, 1e-07],\n"
        "    \"ok\": false\n"
        "  },\n"
        "  \"last\": 3\n"
        "}\n");
}

TEST_CASE("text: aligned values, strings unquoted, the comment after the value", "[document]") {
  const Document doc = {
      {"x", DocumentValue::of(0.1), "m"},
      {"inner", DocumentValue::of(Document{{"s", DocumentValue::of(std::string("t")), ""}}),
       "nested"},
  };
  CHECK(render_document(doc, DocumentFormat::kText) ==
        "x                          0.1 m\n"
        "inner (nested)\n"
        "  s                        t\n");
}

TEST_CASE("a non-finite number is null; scalar_text is the plain form", "[document]") {
  const double inf = std::numeric_limits<double>::infinity();
  const Document doc = {{"a", DocumentValue::of(inf), ""},
                        {"b", DocumentValue::of(std::vector<double>{1.0, std::nan("")}), ""}};
  CHECK(render_document(doc, DocumentFormat::kJson) ==
        "{\n  \"a\": null,\n  \"b\": [1, null]\n}\n");
  CHECK(scalar_text(DocumentValue::of(std::string("a,b"))) == "a,b");
  CHECK(scalar_text(DocumentValue::boolean(true)) == "true");
  CHECK(scalar_text(DocumentValue::of(-0.0)) == "0");
  CHECK(scalar_text(DocumentValue::null()) == "null");
}

TEST_CASE("json_string escapes quotes, backslashes and control characters", "[document]") {
  CHECK(json_string("plain") == "\"plain\"");
  CHECK(json_string("q\"b\\") == "\"q\\\"b\\\\\"");
  CHECK(json_string("n\nt\t") == "\"n\\nt\\t\"");
  CHECK(json_string(std::string("\x01\x1f", 2)) == "\"\\u0001\\u001f\"");
  CHECK(json_string("caf\xc3\xa9") == "\"caf\xc3\xa9\"");  // UTF-8 passes through
}
