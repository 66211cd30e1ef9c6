// Integration tests of lambda-radard's server library on loopback: protocol.md end to end.
#include "testserver.h"

#include "configjson.h"
#include "derivedparams.h"
#include "framecodec.h"
#include "physics.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <thread>

using namespace radar;
using namespace radar::test;

namespace {

// "CONFigure:DDS:BWIDth" -> "CONF:DDS:BWID"
std::string shortHeader(const std::string &pattern)
{
    std::string out;
    bool optional = false;
    for (char ch : pattern) {
        if (ch == '[') {
            optional = true;
            continue;
        }
        if (ch == ']') {
            optional = false;
            continue;
        }
        if (optional)
            continue;
        if (ch == ':' || ch == '*' || ch == '?' || std::isupper(static_cast<unsigned char>(ch)) || std::isdigit(static_cast<unsigned char>(ch)))
            out += ch;
    }
    return out;
}

std::string longHeader(const std::string &pattern)
{
    std::string out;
    for (char ch : pattern) {
        if (ch != '[' && ch != ']')
            out += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    return out;
}

} // namespace

TEST(Server, IdentityNamesTheBackend)
{
    TestServer s;
    auto c = s.connect();
    std::string idn = q(c, "*IDN?");
    EXPECT_NE(idn.find(",Lambda-FAKE,"), std::string::npos) << idn;
    EXPECT_EQ(std::count(idn.begin(), idn.end(), ','), 3);
}

TEST(Server, EveryHeaderIsKnownInShortAndLongForm)
{
    TestServer s;
    auto c = s.connect();
    cmd(c, "INIT:CONT ON");
    std::string list = q(c, "SYST:HELP:HEAD?");
    std::vector<std::string> headers;
    std::size_t start = 0;
    while (start < list.size()) {
        auto comma = list.find(',', start);
        headers.push_back(list.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        start = comma == std::string::npos ? list.size() : comma + 1;
    }
    ASSERT_GT(headers.size(), 50u);
    for (const std::string &h : headers) {
        if (h == "*RST" || h == "SYSTem:LOCK:RELease")
            continue; // side effects checked elsewhere
        for (const std::string &form : {shortHeader(h), longHeader(h)}) {
            int code = form.back() == '?' ? queryCode(c, form) : cmdCode(c, form);
            EXPECT_NE(code, -113) << form;
        }
    }
}

TEST(Server, ConfigurationFieldsRoundTripAndBumpConfigId)
{
    TestServer s;
    auto c = s.connect();
    auto before = nlohmann::json::parse(q(c, "CONF:ALL?"));
    RadarConfig defaults;
    EXPECT_EQ(before["samples"], defaults.adc.samples);
    std::uint32_t id0 = before["config_id"];
    cmd(c, "configure:dds:bwidth 200e6;NINC 256;:CONF:ADC:DIV 4;SAMP 512;:CONF:PROC:WIND HANN;PAD 2");
    cmd(c, "CONF:DDS:PATT TRI;SLOP 100;FST 3932200;:CONF:DET:MODE THR;THR -40.5");
    EXPECT_EQ(q(c, "CONF:DDS:BWID?"), "200000000");
    EXPECT_EQ(q(c, "CONF:DDS:NINC?"), "256");
    EXPECT_EQ(q(c, "CONF:ADC:DIV?"), "4");
    EXPECT_EQ(q(c, "CONF:ADC:SAMP?"), "512");
    EXPECT_EQ(q(c, "CONF:PROC:WIND?"), "HANN");
    EXPECT_EQ(q(c, "CONF:PROC:PAD?"), "2");
    EXPECT_EQ(q(c, "CONF:DDS:PATT?"), "TRI");
    EXPECT_EQ(q(c, "CONF:DDS:SLOP?"), "100");
    EXPECT_EQ(q(c, "CONF:DDS:FST?"), "3932200");
    EXPECT_EQ(q(c, "CONF:DET:MODE?"), "THR");
    EXPECT_EQ(q(c, "CONF:DET:THR?"), "-40.5");
    auto after = nlohmann::json::parse(q(c, "CONF:ALL?"));
    EXPECT_EQ(after["config_id"].get<std::uint32_t>(), id0 + 11) << "every accepted change bumps config_id";
    // STEP = round(BW / (NINCR * 6103.515625))
    EXPECT_EQ(q(c, "CONF:DDS:STEP?"), std::to_string(static_cast<int>(std::lround(200e6 / (256 * kDdsFrequencyUnitHz)))));
    cmd(c, "CONF:ADC:SAMP 512");
    EXPECT_EQ(nlohmann::json::parse(q(c, "CONF:ALL?"))["config_id"], after["config_id"]) << "setting the same value is no change";
    cmd(c, "CONF:PRES DEF");
    auto reset = nlohmann::json::parse(q(c, "CONF:ALL?"));
    reset.erase("config_id");
    EXPECT_EQ(reset, toJson(RadarConfig{}));
}

TEST(Server, MinMaxDefParameters)
{
    TestServer s;
    auto c = s.connect();
    cmd(c, "CONF:DDS:SLOP MAX");
    EXPECT_EQ(q(c, "CONF:DDS:SLOP?"), "1023");
    cmd(c, "CONF:DDS:SLOP MIN");
    EXPECT_EQ(q(c, "CONF:DDS:SLOP?"), "1");
    cmd(c, "CONF:DDS:SLOP DEF");
    EXPECT_EQ(q(c, "CONF:DDS:SLOP?"), "128");
    cmd(c, "CONF:ADC:SAMP MAX");
    EXPECT_EQ(q(c, "CONF:ADC:SAMP?"), std::to_string(kCaptureBufferSamples / 8)) << "MAX follows the divider";
}

TEST(Server, InvalidChangeIsRefusedWholeAndNamesTheRule)
{
    TestServer s;
    auto c = s.connect();
    std::string all = q(c, "CONF:ALL?");
    std::string error;
    EXPECT_FALSE(c.command("CONF:ADC:SAMP 4096", error));
    EXPECT_EQ(errorCode(error), -222);
    EXPECT_NE(error.find("16384"), std::string::npos) << error;
    EXPECT_EQ(cmdCode(c, "CONF:DDS:SLOP 1024"), -222);
    EXPECT_EQ(cmdCode(c, "CONF:DDS:NINC 0"), -222);
    EXPECT_EQ(cmdCode(c, "CONF:DDS:FST 1"), -222);
    EXPECT_EQ(cmdCode(c, "CONF:DDS:SLOP 12.5"), -222);
    EXPECT_EQ(cmdCode(c, "CONF:DDS:SLOP 1e300"), -222);
    EXPECT_EQ(cmdCode(c, "CONF:DDS:SLOP abc"), -104);
    EXPECT_EQ(cmdCode(c, "CONF:DDS:SLOP \"12\""), -104);
    EXPECT_EQ(cmdCode(c, "CONF:DDS:PATT SINE"), -224);
    EXPECT_EQ(cmdCode(c, "CONF:PROC:WIND KAISER"), -224);
    EXPECT_EQ(cmdCode(c, "CONF:PRES FAST"), -224);
    EXPECT_EQ(cmdCode(c, "CONF:DDS:SLOP"), -109);
    EXPECT_EQ(cmdCode(c, "CONF:DDS:SLOP 1,2"), -108);
    EXPECT_EQ(queryCode(c, "CONF:ALL? 1,2"), -108); // one optional config_id at most (extension)
    EXPECT_EQ(q(c, "CONF:ALL?"), all) << "nothing changed";
}

TEST(Server, DerivedMatchesCore)
{
    TestServer s;
    auto c = s.connect();
    cmd(c, "CONF:ADC:DIV 4;SAMP 1024;:CONF:PROC:PAD 4");
    RadarConfig cfg;
    cfg.adc.divider = 4;
    cfg.adc.samples = 1024;
    cfg.processing.padding = 4;
    auto j = nlohmann::json::parse(q(c, "CONF:DER?"));
    DerivedParams d = derive(cfg);
    EXPECT_EQ(j["fft_length"], 4096);
    EXPECT_DOUBLE_EQ(j["sample_rate_hz"].get<double>(), kAdcRateHz / 4);
    EXPECT_DOUBLE_EQ(j["bin_m"].get<double>(), d.binM);
    for (const char *key : {"sweep_s", "bandwidth_hz", "carrier_hz", "bin_hz", "range_min_m", "range_max_m", "capture_s", "ramps_per_capture"})
        EXPECT_TRUE(j.contains(key)) << key;
}

TEST(Server, MeasureReturnsFramesOfTheCurrentConfiguration)
{
    TestServer s;
    auto c = s.connect();
    Frame f = frame(c, "MEAS:IF?");
    EXPECT_EQ(f.kind, FrameKind::If);
    EXPECT_EQ(f.ifCodes.size(), 288u);
    cmd(c, "CONF:ADC:SAMP 256;:CONF:PROC:PAD 2");
    std::uint32_t id = nlohmann::json::parse(q(c, "CONF:ALL?"))["config_id"];
    Frame g = frame(c, "MEAS:IF?");
    EXPECT_EQ(g.ifCodes.size(), 256u) << "the change took effect at the next acquisition";
    EXPECT_EQ(g.configId, id);
    EXPECT_GT(g.seq, f.seq);
    Frame sp = frame(c, "MEAS:SPEC?");
    EXPECT_EQ(sp.kind, FrameKind::Spectrum);
    EXPECT_EQ(sp.spectrumDb.size(), 257u) << "FFT of 512 points: bins 0..256";
}

TEST(Server, TargetsFindTheFakeReflectorsWithinABin)
{
    TestServer s;
    auto c = s.connect();
    auto j = nlohmann::json::parse(q(c, "MEAS:TARG?"));
    ASSERT_TRUE(j.contains("seq"));
    ASSERT_GE(j["targets"].size(), 1u);
    double binM = derive(RadarConfig{}).binM;
    // The fake backend's strongest tone is at 5 m (tonegenerator.cpp).
    EXPECT_NEAR(j["targets"][0]["range_m"].get<double>(), 5.0, binM);
    EXPECT_TRUE(j["targets"][0].contains("level_db"));
}

TEST(Server, ContinuousFetchWithAfterSeqGivesConsecutiveFrames)
{
    TestServer s(fakeOptions(false)); // paced at the module's ~250/s: a client keeps up
    auto c = s.connect();
    cmd(c, "INIT:CONT ON");
    EXPECT_EQ(q(c, "INIT:CONT?"), "1");
    Frame first = frame(c, "FETC:IF?");
    std::uint64_t last = first.seq;
    for (int i = 0; i < 50; ++i) {
        Frame f = frame(c, "FETC:IF? " + std::to_string(last));
        EXPECT_EQ(f.seq, last + 1);
        last = f.seq;
    }
    Frame sp = frame(c, "FETC:SPEC? " + std::to_string(last - 5));
    EXPECT_EQ(sp.seq, last - 4) << "the oldest frame after after_seq";
    EXPECT_EQ(sp.kind, FrameKind::Spectrum);
    cmd(c, "INIT:CONT OFF");
}

TEST(Server, FetchTimesOutWithDataStale)
{
    TestServer s;
    auto c = s.connect();
    std::string answer, error;
    EXPECT_FALSE(c.query("FETC:IF? 1000000", answer, error));
    EXPECT_EQ(errorCode(error), -230) << error;
    EXPECT_EQ(q(c, "*IDN?").substr(0, 5), q(c, "*IDN?").substr(0, 5)) << "connection still usable";
}

TEST(Server, ErrorQueueOverflowAndClear)
{
    TestServer s;
    RawConnection r(s.srv->port());
    std::string msg;
    for (int i = 0; i < 40; ++i)
        msg += "BAD:HEADER" + std::to_string(i) + ";";
    r.write(msg + "SYST:ERR:COUN?\n");
    std::string line;
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "32");
    std::string all;
    for (int i = 0; i < 31; ++i)
        all += "SYST:ERR?;";
    r.write(all + "SYST:ERR?;SYST:ERR?\n");
    for (int i = 0; i < 31; ++i) {
        ASSERT_TRUE(r.read(line));
        EXPECT_EQ(errorCode(line), -113) << line;
    }
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "-350,\"Queue overflow\"");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "0,\"No error\"");
    r.write("FOO;*CLS;SYST:ERR?\n");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "0,\"No error\"");
}

TEST(Server, OverlongMessageIsDiscardedAndConnectionStaysUsable)
{
    TestServer s;
    RawConnection r(s.srv->port());
    r.write("POSE " + std::string(70 * 1024, '1') + "\n*IDN?;:SYST:ERR?\n");
    std::string line;
    ASSERT_TRUE(r.read(line));
    EXPECT_NE(line.find("Lambda-"), std::string::npos);
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(errorCode(line), -363) << line;
    // A scene may be larger: on the fake backend it reaches the command (and gets -241).
    std::string json(100 * 1024, ' ');
    r.write("SIM:SCEN #6" + std::to_string(json.size()) + json + ";:SYST:ERR?\n");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(errorCode(line), -241) << line;
}

TEST(Server, GarbageNeverDisturbsTheServerOrOthers)
{
    TestServer s;
    auto good = s.connect();
    std::mt19937 rng(1234);
    for (int k = 0; k < 8; ++k) {
        RawConnection r(s.srv->port());
        std::string junk;
        for (int i = 0; i < 20000; ++i) {
            char ch = static_cast<char>(rng() & 0xFF);
            junk += ch == '#' ? '!' : ch; // a declared block may legitimately swallow what follows
        }
        r.write(junk + "\n*CLS;*IDN?\n");
        std::string line;
        bool found = false;
        while (r.read(line, 3000)) {
            if (line.find(",Lambda-FAKE,") != std::string::npos) {
                found = true;
                break;
            }
        }
        EXPECT_TRUE(found) << "round " << k;
        EXPECT_NE(q(good, "*IDN?").find("Lambda-FAKE"), std::string::npos);
    }
}

TEST(Server, ManyClientsAtOnce)
{
    TestServer s;
    std::vector<client::SyncClient> clients;
    for (int i = 0; i < 20; ++i)
        clients.push_back(s.connect());
    cmd(clients[0], "INIT:CONT ON");
    for (auto &c : clients) {
        EXPECT_NE(q(c, "*IDN?").find("Lambda-FAKE"), std::string::npos);
        Frame f = frame(c, "FETC:IF?");
        EXPECT_EQ(f.ifCodes.size(), 288u);
    }
}

TEST(Server, LockGivesExclusiveControlUntilReleasedOrClosed)
{
    TestServer s;
    auto a = s.connect();
    auto b = s.connect();
    EXPECT_EQ(q(a, "SYST:LOCK:REQ?"), "1");
    EXPECT_EQ(q(a, "SYST:LOCK:REQ?"), "1") << "already held";
    EXPECT_EQ(q(b, "SYST:LOCK:REQ?"), "0");
    EXPECT_EQ(q(a, "SYST:LOCK?"), "1");
    EXPECT_EQ(q(b, "SYST:LOCK?"), "0");
    for (const char *c : {"CONF:ADC:SAMP 256", "*RST", "PTU:PAN 10", "SWE:ANGL 5", "STAG:POS 0.1", "CONF:PRES DEF"})
        EXPECT_EQ(cmdCode(b, c), -203) << c;
    EXPECT_EQ(q(b, "CONF:ADC:SAMP?"), "288") << "queries still work";
    EXPECT_EQ(frame(b, "MEAS:IF?").ifCodes.size(), 288u) << "measurements still work";
    EXPECT_EQ(cmdCode(b, "SYST:LOCK:REL"), -203) << "only the holder releases";
    cmd(a, "CONF:ADC:SAMP 256");
    cmd(a, "SYST:LOCK:REL");
    EXPECT_EQ(q(b, "SYST:LOCK:REQ?"), "1");
    EXPECT_EQ(cmdCode(a, "CONF:ADC:SAMP 288"), -203);
    {
        RawConnection holder(s.srv->port());
        // b releases, the raw connection takes the lock and vanishes abruptly.
        cmd(b, "SYST:LOCK:REL");
        holder.write("SYST:LOCK:REQ?\n");
        std::string line;
        ASSERT_TRUE(holder.read(line));
        EXPECT_EQ(line, "1");
        EXPECT_EQ(cmdCode(a, "CONF:ADC:SAMP 288"), -203);
        holder.abortWithReset();
    }
    std::string answer;
    for (int i = 0; i < 100 && answer != "1"; ++i) {
        answer = q(a, "SYST:LOCK:REQ?");
        if (answer != "1")
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_EQ(answer, "1") << "a closed connection releases its lock";
}

TEST(Server, TokenAuthentication)
{
    std::string path = std::string(RADAR_BINARY_DIR) + "/driver-test-token.txt";
    {
        std::ofstream out(path);
        out << "  s3cret-token \nsecond line ignored\n";
    }
    auto o = fakeOptions();
    o.tokenFile = path;
    TestServer s(o);
    auto c = s.connect();
    EXPECT_NE(q(c, "*IDN?").find("Lambda-"), std::string::npos) << "*IDN? works before authentication";
    EXPECT_EQ(queryCode(c, "CONF:ALL?"), -203);
    EXPECT_EQ(cmdCode(c, "CONF:ADC:SAMP 256"), -203);
    EXPECT_EQ(cmdCode(c, "SYST:AUTH \"wrong\""), -203);
    EXPECT_EQ(cmdCode(c, "INIT:CONT ON"), -203);
    cmd(c, "SYST:AUTH \"s3cret-token\"");
    cmd(c, "CONF:ADC:SAMP 256");
    EXPECT_EQ(q(c, "CONF:ADC:SAMP?"), "256");
    auto other = s.connect();
    EXPECT_EQ(queryCode(other, "CONF:ADC:SAMP?"), -203) << "authentication is per connection";
}

TEST(Server, BadTokenFileFailsToStart)
{
    auto o = fakeOptions();
    o.tokenFile = "/nonexistent/token";
    o.port = 0;
    o.quiet = true;
    server::RadarServer srv(o);
    std::string error;
    EXPECT_FALSE(srv.start(error));
    EXPECT_NE(error.find("token"), std::string::npos) << error;
}

TEST(Server, SimulationCommandsNeedTheSimBackend)
{
    TestServer s;
    auto c = s.connect();
    for (const char *line : {"SIM:SENS 0,0,1,0", "SIM:SAMP brick", "SIM:DRIV ON", "SIM:SEED 3"})
        EXPECT_EQ(cmdCode(c, line), -241) << line;
    EXPECT_EQ(queryCode(c, "SIM:SCEN?"), -241);
}

TEST(Server, ResetStopsAcquisitionAndRestoresDefaults)
{
    TestServer s;
    auto c = s.connect();
    cmd(c, "INIT:CONT ON;:CONF:ADC:SAMP 100");
    cmd(c, "*RST");
    EXPECT_EQ(q(c, "INIT:CONT?"), "0");
    EXPECT_EQ(q(c, "CONF:ADC:SAMP?"), "288");
}

TEST(Server, ConfAllSetsSeveralFieldsInOneChange)
{
    TestServer s;
    auto c = s.connect();
    std::uint32_t id0 = nlohmann::json::parse(q(c, "CONF:ALL?"))["config_id"];
    // 16384 samples at divider 1 would need two ordered commands; as one change it is direct.
    cmd(c, "CONF:ADC:DIV 1");
    cmd(c, "CONF:ALL '{\"samples\":16384,\"window\":\"HANN\"}'");
    auto j = nlohmann::json::parse(q(c, "CONF:ALL?"));
    EXPECT_EQ(j["samples"], 16384);
    EXPECT_EQ(j["window"], "HANN");
    EXPECT_EQ(j["config_id"].get<std::uint32_t>(), id0 + 2);
    std::string before = q(c, "CONF:ALL?");
    EXPECT_EQ(cmdCode(c, "CONF:ALL '{\"divider\":8}'"), -222) << "16384 x 8 exceeds the buffer";
    std::string error;
    EXPECT_FALSE(c.command("CONF:ALL '{\"bogus\":1}'", error));
    EXPECT_NE(error.find("bogus"), std::string::npos) << "core's fromJson names the unknown key: " << error;
    EXPECT_EQ(cmdCode(c, "CONF:ALL 'not json'"), -224);
    EXPECT_EQ(cmdCode(c, "CONF:ALL 12"), -104);
    EXPECT_EQ(q(c, "CONF:ALL?"), before) << "refused whole";
    // The answer of CONF:ALL? is accepted back as it is.
    cmd(c, "CONF:PRES DEF");
    std::string json = before;
    std::string quoted = "'" + json + "'";
    cmd(c, "CONF:ALL " + quoted);
    auto back = nlohmann::json::parse(q(c, "CONF:ALL?"));
    auto orig = nlohmann::json::parse(before);
    back.erase("config_id");
    orig.erase("config_id");
    EXPECT_EQ(back, orig);
}

TEST(Server, SyntaxErrorsReachTheQueueAndLaterUnitsStillRun)
{
    TestServer s;
    RawConnection r(s.srv->port());
    std::string bad = "CONF\x01:ALL?";
    r.write(bad + ";SYST:ERR?\n");
    std::string line;
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(errorCode(line), -101) << line;
    r.write("POSE 1 2;:SYST:ERR?\n");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(errorCode(line), -102) << line;
    r.write("CONF:ADC:SAMP?;:CONF:ADC:SAMP?\n");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "288");
    ASSERT_TRUE(r.read(line));
    EXPECT_EQ(line, "288") << "one response line per query";
}

TEST(Server, ClientsBeyondTheLimitGetAnExecutionError)
{
    auto o = fakeOptions();
    o.maxClients = 2;
    TestServer s(o);
    auto a = s.connect();
    auto b = s.connect();
    q(a, "*IDN?");
    q(b, "*IDN?");
    RawConnection third(s.srv->port());
    std::string line;
    ASSERT_TRUE(third.read(line));
    EXPECT_EQ(errorCode(line), -200) << line;
    EXPECT_TRUE(third.closedByPeer(2000));
    EXPECT_NE(q(a, "*IDN?").find("Lambda-"), std::string::npos);
}

