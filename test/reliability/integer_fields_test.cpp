// Every integer field of the files the tool reads back (mdp.json, pareto.json, schedule.csv, the
// PRISM explicit files) is set in turn to 2^31, 2^32 + 2 and 2^64 + 2. The reader must either
// refuse it with an InputError that names the field (JSON: its path; CSV: field and line;
// explicit files: the line and the value), or keep exactly the value written: never a wrapped
// one (a state's i of 2^32 + 2 was read as 2) and never another exception or a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "abstraction/mdp_json.h"
#include "test/cli/cli_runner.h"
#include "common/input_error.h"
#include "exporters/explicit_reader.h"
#include "test/reliability/scratch_dir.h"
#include "solver/schedule.h"
#include "validation/design_comparison.h"

namespace tradeoff {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;

const std::vector<std::string> kValues = {"2147483648", "4294967298", "18446744073709551618"};
const std::string kBeyond64 = "18446744073709551618";

// A small OUT with every file: abstract, pareto and a schedule of tiny at 200 particles.
class IntegerFields : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new ScratchDir;
    out_ = *scratch_ / "out";
    const std::string tiny = std::string(TRADEOFF_SOURCE_DIR) + "/scenarios/tiny.yaml";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"abstract", tiny, "-o", out_, "-N", "200", "-q"}, {"pareto", out_},
          {"schedule", out_, "--sigma", "on"}}) {
      const auto r = run_cli(args, scratch_->path());
      ASSERT_EQ(r.exit_code, 0) << args[0] << ": " << r.err;
    }
  }
  static void TearDownTestSuite() {
    delete scratch_;
    scratch_ = nullptr;
  }
  static ScratchDir* scratch_;
  static std::string out_;
};
ScratchDir* IntegerFields::scratch_ = nullptr;
std::string IntegerFields::out_;

// The JSON pointer of every integer leaf.
void integer_leaves(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  if (j.is_number_integer()) out.push_back(at);
  if (j.is_array())
    for (std::size_t k = 0; k < j.size(); ++k) integer_leaves(j[k], at / k, out);
  if (j.is_object())
    for (const auto& [key, value] : j.items()) integer_leaves(value, at / key, out);
}

// "/states/3/choices/0/transitions/1/0" -> "states[3].choices[0].transitions[1][0]", as readers name it.
std::string field_name(const json::json_pointer& p) {
  std::string out;
  std::stringstream ss(p.to_string());
  std::string part;
  std::getline(ss, part, '/');  // before the first '/'
  while (std::getline(ss, part, '/')) {
    if (!part.empty() && part.find_first_not_of("0123456789") == std::string::npos)
      out += "[" + part + "]";
    else
      out += (out.empty() ? "" : ".") + part;
  }
  return out;
}

// `doc` with the leaf at `p` replaced by the number `value` (which need not fit any C++ type).
std::string with_value(json doc, const json::json_pointer& p, const std::string& value) {
  doc[p] = "@@VALUE@@";
  std::string text = doc.dump(1);
  const auto at = text.find("\"@@VALUE@@\"");
  return text.replace(at, 11, value);
}

// The value at `p` as written back, compared as text with the one given.
bool reads_back(const json& written, const json::json_pointer& p, const std::string& value) {
  return written.contains(p) && written[p].is_number_integer() && written[p].dump() == value;
}

TEST_F(IntegerFields, MdpJsonFieldsAreRefusedByNameOrReadExactly) {
  const json doc = json::parse(slurp(out_ + "/mdp.json"));
  std::vector<json::json_pointer> leaves;
  integer_leaves(doc, json::json_pointer(), leaves);
  ASSERT_GT(leaves.size(), 50u);  // version, waypoints, particles, seed, ids, i, j, counts ...
  int refused_beyond_64 = 0, wrap_checked = 0;
  for (const auto& p : leaves)
    for (const std::string& value : kValues) {
      const std::string field = field_name(p);
      std::istringstream in(with_value(doc, p, value));
      try {
        const TriangularMdp mdp = read_mdp_json(in, "mdp.json");
        EXPECT_NE(value, kBeyond64) << field << " = " << value << " was accepted";
        std::ostringstream back;
        write_mdp_json(mdp, back);
        EXPECT_TRUE(reads_back(json::parse(back.str()), p, value)) << field << " = " << value << " was read as another number";
        ++wrap_checked;
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << field << " = " << value << ": " << e.what();
        refused_beyond_64 += value == kBeyond64;
      }
    }
  EXPECT_EQ(refused_beyond_64, static_cast<int>(leaves.size()));
  EXPECT_GT(wrap_checked, 0);  // seed and timeouts are 64-bit: 2^32 + 2 is kept
}

TEST_F(IntegerFields, ParetoJsonNumberingIsRefusedByNameAndTheRestIsNotRead) {
  const std::string path = *scratch_ / "pareto.json";
  const json doc = json::parse(slurp(out_ + "/pareto.json"));
  const FrontFile base = read_front_json(out_ + "/pareto.json");
  std::vector<json::json_pointer> leaves;
  integer_leaves(doc, json::json_pointer(), leaves);
  int numbering = 0;
  for (const auto& p : leaves)
    for (const std::string& value : kValues) {
      const std::string field = field_name(p);
      // The fields the readers use: the version and the vertex numbers.
      const bool used = field == "version" || (field.size() > 7 && field.compare(field.size() - 7, 7, ".vertex") == 0);
      std::ofstream(path) << with_value(doc, p, value);
      try {
        const FrontFile f = read_front_json(path);
        EXPECT_FALSE(used) << field << " = " << value << " was accepted";
        EXPECT_EQ(f.vertices.size(), base.vertices.size()) << field;
        for (std::size_t v = 0; v < f.vertices.size() && v < base.vertices.size(); ++v)
          EXPECT_EQ(f.vertices[v].energy_j, base.vertices[v].energy_j) << field;
      } catch (const InputError& e) {
        EXPECT_TRUE(used) << field << " = " << value << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find("field '" + field + "'"), std::string::npos) << e.what();
        numbering += used;
      }
    }
  EXPECT_GE(numbering, 3 * 2);  // at least the version and one vertex, each value
}

TEST_F(IntegerFields, ScheduleCsvIndicesAreRefusedWithFieldAndLine) {
  std::vector<std::string> lines;
  {
    std::istringstream in(slurp(out_ + "/schedule.csv"));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  int refused = 0;
  for (std::size_t row = 0; row < lines.size(); ++row) {
    if (lines[row].empty() || lines[row][0] == '#' || lines[row].rfind("i,", 0) == 0) continue;
    for (int column = 0; column < 2; ++column)
      for (const std::string& value : kValues) {
        std::vector<std::string> edited = lines;
        const auto comma = edited[row].find(',');
        std::string& l = edited[row];
        l = column == 0 ? value + l.substr(comma) : l.substr(0, comma + 1) + value + l.substr(l.find(',', comma + 1));
        std::string text;
        for (const std::string& e : edited) text += e + "\n";
        std::istringstream in(text);
        try {
          (void)read_schedule_csv(in, "schedule.csv");
          ADD_FAILURE() << "row " << row << " column " << column << " = " << value << " was accepted";
        } catch (const InputError& e) {
          const std::string want = "schedule.csv:" + std::to_string(row + 1) + ": field '" + (column ? "j" : "i") + "'";
          EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
          ++refused;
        }
      }
  }
  EXPECT_GT(refused, 30);
}

// The explicit files: every integer token (states, choices, targets, label indices, header
// counts; not the probabilities and rewards, which are real numbers).
TEST_F(IntegerFields, ExplicitFileIntegersAreRefusedWithLineAndValue) {
  std::vector<std::string> trew_names;
  for (const auto& e : fs::directory_iterator(out_))
    if (e.path().extension() == ".trew") trew_names.push_back(e.path().filename().string());
  ASSERT_FALSE(trew_names.empty());
  std::map<std::string, std::string> files = {{"model.tra", slurp(out_ + "/model.tra")},
                                              {"model.lab", slurp(out_ + "/model.lab")}};
  for (const std::string& t : trew_names) files[t] = slurp(out_ + "/" + t);
  auto read = [&](const std::map<std::string, std::string>& f) {
    std::istringstream tra(f.at("model.tra")), lab(f.at("model.lab"));
    std::vector<std::unique_ptr<std::istringstream>> trews;
    exporters::ExplicitSources src{&tra, "model.tra", &lab, "model.lab", {}, 0};
    for (const std::string& t : trew_names) {
      trews.push_back(std::make_unique<std::istringstream>(f.at(t)));
      src.trew.push_back({trews.back().get(), t});
    }
    return exporters::read_explicit_model(src);
  };
  (void)read(files);  // the unedited files are read
  int refused = 0;
  for (const auto& [name, text] : files) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    const bool rows_with_value = name != "model.lab";  // .tra and .trew: the 4th column is a real number
    for (std::size_t n = 0; n < lines.size(); ++n) {
      if (lines[n].empty() || lines[n][0] == '#') continue;
      // Token starts and lengths of the integers on this line ("0=\"init\"" and "3:" hold one too).
      std::vector<std::pair<std::size_t, std::size_t>> tokens;
      std::size_t column = 0;
      for (std::size_t k = 0; k < lines[n].size();) {
        if (lines[n][k] == ' ') {
          ++k;
          continue;
        }
        const std::size_t start = k;
        while (k < lines[n].size() && lines[n][k] != ' ') ++k;
        std::size_t digits = start;
        while (digits < k && std::isdigit(static_cast<unsigned char>(lines[n][digits]))) ++digits;
        const bool real_column = rows_with_value && column == 3;
        if (digits > start && !real_column) tokens.push_back({start, digits - start});
        ++column;
      }
      for (const auto& [start, length] : tokens)
        for (const std::string& value : kValues) {
          std::map<std::string, std::string> edited = files;
          std::vector<std::string> l = lines;
          l[n].replace(start, length, value);
          std::string joined;
          for (const std::string& s : l) joined += s + "\n";
          edited[name] = joined;
          // A label's declared index is a 64-bit key: a label no state carries may have any.
          const bool declarations = name == "model.lab" && lines[n].find('=') != std::string::npos;
          try {
            (void)read(edited);
            if (!declarations || value == kBeyond64) ADD_FAILURE() << name << ":" << n + 1 << " = " << value << " was accepted";
          } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(name + ":"), std::string::npos) << what;
            // A label declared under another index leaves the states' label 0 undeclared instead.
            const bool declaration = name == "model.lab" && what.find("is not declared") != std::string::npos;
            if (!declaration) {
              EXPECT_NE(what.find(value), std::string::npos) << name << ":" << n + 1 << ": " << what;
            }
            ++refused;
          }
        }
    }
  }
  EXPECT_GT(refused, 100);
}

}  // namespace
}  // namespace tradeoff
