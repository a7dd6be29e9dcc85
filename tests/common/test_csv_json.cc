#include "common/csv.h"
#include "common/json_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <limits>
#include <vector>

using namespace hotpress;

TEST(Csv, WriteThenReadRoundTrips)
{
  const auto path = std::filesystem::temp_directory_path() / "hotpress_csv_test.csv";
  {
    CsvWriter w(path.string(), {"time_s", "stage", "relative_density"});
    w.write_row({format_number(0.0), "loading", format_number(0.665)});
    w.write_row({format_number(60.5), "heating", format_number(1.0 / 3.0)});
  }
  const CsvTable t = read_csv(path.string());
  ASSERT_EQ(t.header.size(), 3u);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][1], "heating");
  const auto rho = t.numeric_column("relative_density");
  EXPECT_NEAR(rho[1], 1.0 / 3.0, 1e-10);
  EXPECT_THROW(t.column("nope"), std::runtime_error);
  std::filesystem::remove(path);
}

TEST(Csv, ReportsRaggedRowsAndBadNumbers)
{
  const auto path = std::filesystem::temp_directory_path() / "hotpress_csv_bad.csv";
  {
    std::ofstream o(path);
    o << "# a comment\na,b\n1,2\n3\n";
  }
  EXPECT_THROW(read_csv(path.string()), std::runtime_error);
  {
    std::ofstream o(path);
    o << "a,b\n1,x\n";
  }
  const auto t = read_csv(path.string());
  EXPECT_THROW(t.numeric_column("b"), std::runtime_error);
  EXPECT_THROW(read_csv("/nonexistent/file.csv"), std::runtime_error);
  std::filesystem::remove(path);
}

TEST(Json, DumpsNestedDocumentsAndNullsNonFinite)
{
  Json j;
  j["name"]    = "process I";
  j["density"] = 0.99;
  j["ok"]      = true;
  j["bad"]     = std::numeric_limits<double>::quiet_NaN();
  j["list"].push_back(1);
  j["list"].push_back("two");
  j["nested"]["x"] = 1.5;
  j["modules"]     = Json(Json::Array{Json("dem"), Json("fem")});
  j["members"]     = Json(Json::Object{{"z", 1}, {"a", 2}});
  // keys in insertion order; doubles in their shortest round-trip text
  EXPECT_EQ(j.dump(0), "{\"name\":\"process I\",\"density\":0.99,\"ok\":true,"
                       "\"bad\":null,\"list\":[1,\"two\"],\"nested\":{\"x\":1.5},"
                       "\"modules\":[\"dem\",\"fem\"],\"members\":{\"z\":1,\"a\":2}}");
  EXPECT_EQ(json_escape("a\"b\n"), "\"a\\\"b\\n\"");
  EXPECT_EQ(j.at("nested").at("x").number(), 1.5);
  EXPECT_EQ(j.at("ok").number(), 1.0);
  EXPECT_THROW(j.at("nope"), std::logic_error);
  EXPECT_THROW(j.at("name").number(), std::logic_error);
}

TEST(Json, IndentedLayoutAsSummaryJsonHasIt)
{
  // what readers of summary.json match on: two spaces a level, "key": value
  Json j;
  j["results"]["interrupted"] = false;
  j["results"]["steps"]       = 12345u;
  j["results"]["stages"]      = Json::array();
  j["warnings"]               = Json::array();
  EXPECT_EQ(j.dump(2), "{\n  \"results\": {\n    \"interrupted\": false,\n    \"steps\": 12345,\n"
                       "    \"stages\": []\n  },\n  \"warnings\": []\n}");
}

TEST(Json, NumbersReadBackExactly)
{
  Json j = Json::array();
  const std::vector<double> values = {0.1 + 0.2, 1.0 / 3.0, 3600.1218880577999, -2.5e-300, 1e300,
                                      6.02214076e23, 0.0, -0.0, 1800.0};
  for (const double v : values)
    j.push_back(v);
  j.push_back(std::numeric_limits<long long>::max());
  j.push_back(std::numeric_limits<unsigned long long>::max());
  const Json back = parse_json(j.dump(0));
  for (std::size_t k = 0; k < values.size(); ++k)
    EXPECT_EQ(back[k].get<double>(), values[k]) << k;
  EXPECT_EQ(back[values.size()].get<long long>(), std::numeric_limits<long long>::max());
  EXPECT_EQ(back[values.size() + 1].get<unsigned long long>(),
            std::numeric_limits<unsigned long long>::max());
}

TEST(Json, InvalidUtf8NeverReachesTheText)
{
  // a Latin-1 title, a stray continuation byte, a truncated sequence: each
  // becomes U+FFFD; valid UTF-8 passes as it is
  Json j;
  j["title"]  = std::string("Probe \xe9 1");
  j["label"]  = std::string("a\x80z");
  j["cut"]    = std::string("\xe2\x82");
  j["ok"]     = std::string("\xc2\xb5m, \xc2\xb0" "C");
  const std::string text = j.dump(2);
  const Json        back = parse_json(text); // the library refuses invalid UTF-8 when reading
  EXPECT_EQ(back["title"].get<std::string>(), "Probe \xef\xbf\xbd 1");
  EXPECT_EQ(back["label"].get<std::string>(), "a\xef\xbf\xbdz");
  EXPECT_EQ(back["ok"].get<std::string>(), "\xc2\xb5m, \xc2\xb0" "C");
  EXPECT_EQ(valid_utf8("x\xffy"), "x\xef\xbf\xbdy");
  // verbatim JSON text with a Latin-1 byte in a string (as ParameterHandler prints a title)
  const Json scene = Json::raw("{\"Run\": {\"title\": \"Latin \xe9\"}}");
  EXPECT_EQ(scene["Run"]["title"].get<std::string>(), "Latin \xef\xbf\xbd");
  EXPECT_THROW(parse_json("[\"\xe9\"]"), std::runtime_error);
}

TEST(Json, RawTextBecomesPartOfTheTree)
{
  Json j;
  j["scene"] = Json::raw("{\n    \"Run\": {\n        \"title\": \"a \\/ b\",\n        \"seed\": \"1\"\n    }\n}");
  Json st;
  st["stage_ended"] = "heating";
  st["time_s"]      = 60.5;
  j["stages"].push_back(Json::raw(st.dump(0)));
  EXPECT_EQ(j.dump(0), "{\"scene\":{\"Run\":{\"title\":\"a / b\",\"seed\":\"1\"}},"
                       "\"stages\":[{\"stage_ended\":\"heating\",\"time_s\":60.5}]}");
  EXPECT_THROW(Json::raw("{\"a\": }"), std::runtime_error);
}

TEST(Json, ReadsASummaryLikeDocument)
{
  const Json j = parse_json(R"({
    "results": {"heating_start_s": 1234.5, "stopped_early": false, "steps": 12},
    "model_vs_measurement": {"points": [
      {"point": "1", "t_heating_min": 10, "measured_relative_density": 0.7, "model_relative_density": null},
      {"point": "2", "t_heating_min": -2.5e-1, "measured_relative_density": 0.75, "model_relative_density": 0.74}
    ], "rms_error": null},
    "name": "a \"quoted\" \\ path\/x \u00e9\ud83d\ude00",
    "empty": {}, "list": []
  })");
  EXPECT_EQ(number_at(j, "/results/heating_start_s", 0.0), 1234.5);
  EXPECT_EQ(number_at(j, "/results/steps", 0.0), 12.0);
  EXPECT_EQ(number_at(j, "/model_vs_measurement/points/1/t_heating_min", 0.0), -0.25);
  EXPECT_TRUE(std::isnan(number_at(j, "/model_vs_measurement/points/0/model_relative_density", NAN)));
  EXPECT_EQ(j["name"].get<std::string>(), "a \"quoted\" \\ path/x \xc3\xa9\xf0\x9f\x98\x80");
  // absent members, wrong types, paths through values: the fallback, never an error
  EXPECT_EQ(number_at(j, "/nope/deeper/3", -1.0), -1.0);
  EXPECT_EQ(number_at(j, "/model_vs_measurement/points/7/t_heating_min", -1.0), -1.0);
  EXPECT_EQ(number_at(j, "/name", 2.0), 2.0);
  EXPECT_EQ(number_at(j, "/name/x", 2.0), 2.0);
  EXPECT_EQ(number_at(j, "/list/x", 2.0), 2.0);
  EXPECT_EQ(j.begin().key(), "results"); // file order
}

TEST(Json, RejectsMalformedTextNamingSourceAndOffset)
{
  for (const char *bad : {"", "{", "{\"a\" 1}", "[1,]", "[1 2]", "01", "1.", "-", "tru", "\"abc",
                          "{\"a\":1}x", "\"\\q\"", "\"\\ud800\"", "nul"})
    EXPECT_THROW(parse_json(bad, "test"), std::runtime_error) << "'" << bad << "'";
  try
    {
      parse_json("[1, 2, }", "summary.json");
      FAIL();
    }
  catch (const std::runtime_error &e)
    {
      EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("byte 8"), std::string::npos) << e.what();
    }
  EXPECT_THROW(read_json_file("/nonexistent/summary.json"), std::runtime_error);
}
