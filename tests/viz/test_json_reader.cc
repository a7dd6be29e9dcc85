// The small JSON reader the plots use for summary.json.

#include "viz/json_reader.h"

#include <gtest/gtest.h>

#include <cmath>

using hotpress::viz::JsonValue;
using hotpress::viz::parse_json;

TEST(JsonReader, ReadsASummaryLikeDocument)
{
  const JsonValue j = parse_json(R"({
    "results": {"heating_start_s": 1234.5, "stopped_early": false, "steps": 12},
    "model_vs_measurement": {"points": [
      {"point": "1", "t_heating_min": 10, "measured_relative_density": 0.7, "model_relative_density": null},
      {"point": "2", "t_heating_min": -2.5e-1, "measured_relative_density": 0.75, "model_relative_density": 0.74}
    ], "rms_error": null},
    "name": "a \"quoted\" \\ path\/x \u00e9\ud83d\ude00",
    "empty": {}, "list": []
  })");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["results"]["heating_start_s"].number(0.0), 1234.5);
  EXPECT_FALSE(j["results"]["stopped_early"].boolean(true));
  const JsonValue &p = j["model_vs_measurement"]["points"];
  ASSERT_TRUE(p.is_array());
  ASSERT_EQ(p.size(), 2u);
  EXPECT_TRUE(p[0]["model_relative_density"].is_null());
  EXPECT_TRUE(std::isnan(p[0]["model_relative_density"].number(NAN)));
  EXPECT_EQ(p[1]["t_heating_min"].number(0.0), -0.25);
  EXPECT_EQ(p[1]["point"].string(), "2");
  EXPECT_EQ(j["name"].string(), "a \"quoted\" \\ path/x \xc3\xa9\xf0\x9f\x98\x80");
  EXPECT_TRUE(j["empty"].is_object());
  EXPECT_EQ(j["list"].size(), 0u);
  // absent members and wrong types are null values, never errors
  EXPECT_TRUE(j["nope"]["deeper"][3].is_null());
  EXPECT_EQ(p[7]["t_heating_min"].number(-1.0), -1.0);
  EXPECT_EQ(j["name"].number(2.0), 2.0);
  EXPECT_EQ(j.keys().front(), "results");
}

TEST(JsonReader, RejectsMalformedText)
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
      EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("offset 7"), std::string::npos);
    }
}
