// phantom-conformance: runs every GPU conformance case on the chosen Vulkan device, each in its own
// Vulkan context under the Khronos validation layer with synchronization validation, and prints
// one line per case and a closing "N passed, M failed". Exit 1 if any case failed.
#include "apps/common/cli.h"
#include "apps/phantom-conformance/conformance_case.h"
#include "engine/io/atomic_file.h"

#include <chrono>
#include <cstdio>
#include <regex>
#include <sstream>

namespace {

using namespace phantom;

struct Outcome {
    std::string name;
    bool passed = false;
    conformance::CaseResult result;
    size_t messages = 0;
    double seconds = 0;
    std::string failure;
    std::string device;  // the device's name and how it binds descriptors
};

Outcome runCase(const conformance::ConformanceCase& c, const std::string& device, bool pushDescriptors) {
    Outcome outcome;
    outcome.name = c.name;
    const auto start = std::chrono::steady_clock::now();
    try {
        vk::ContextOptions options;
        options.validate = true;
        options.device = device;
        options.applicationName = "phantom-conformance";
        options.echoMessages = !c.expectsValidationMessages;
        options.pushDescriptors = pushDescriptors;
        vk::Context context(options);
        outcome.device = context.deviceName() + ", " + context.describeDescriptorBinding();
        outcome.result = c.run(context);
        outcome.messages = context.validationMessageCount();
        outcome.passed = outcome.result.passed && (c.expectsValidationMessages || outcome.messages == 0);
        if (!c.expectsValidationMessages && outcome.messages > 0) {
            outcome.failure = std::to_string(outcome.messages) + " validation message(s)";
        }
    } catch (const std::exception& error) {
        outcome.passed = false;
        outcome.failure = error.what();
    }
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return outcome;
}

std::string xmlEscape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '&': out += "&amp;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string junit(const std::vector<Outcome>& outcomes, const std::string& device) {
    size_t failures = 0;
    for (const Outcome& o : outcomes) failures += o.passed ? 0 : 1;
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"phantom-conformance\" tests=\""
        << outcomes.size() << "\" failures=\"" << failures << "\">\n";
    for (const Outcome& o : outcomes) {
        xml << "  <testcase classname=\"" << xmlEscape(device) << "\" name=\"" << xmlEscape(o.name) << "\" time=\""
            << o.seconds << "\">\n";
        xml << "    <system-out>error " << o.result.error << " tolerance " << o.result.tolerance << ": "
            << xmlEscape(o.result.detail) << "</system-out>\n";
        if (!o.passed) xml << "    <failure message=\"" << xmlEscape(o.failure.empty() ? o.result.detail : o.failure) << "\"/>\n";
        xml << "  </testcase>\n";
    }
    xml << "</testsuite>\n";
    return xml.str();
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"phantom-conformance: the GPU conformance suite, on any Vulkan device, under validation.",
                 "phantom-conformance"};
    std::string device, junitPath, filter;
    bool list = false, noPushDescriptors = false;
    app.add_option("--device", device, "Vulkan device: index or part of its name");
    app.add_flag("--no-push-descriptors", noPushDescriptors,
                 "bind descriptor sets even where the device has push descriptors (also PHANTOM_NO_PUSH_DESCRIPTORS=1)");
    app.add_option("--junit", junitPath, "also write the results as JUnit XML");
    app.add_option("--case", filter, "run only the cases whose name matches this regular expression");
    app.add_flag("--list", list, "list the cases and exit");
    std::string data = conformance::caseDataDirectory().string();
    app.add_option("--data", data, "directory of the cases' meshes and probes")->check(CLI::ExistingDirectory);
    return apps::runMain(app, argc, argv, [&] {
        conformance::setCaseDataDirectory(data);
        std::vector<conformance::ConformanceCase> cases = conformance::foundationCases();
        for (auto& c : conformance::environmentLightingCases()) cases.push_back(std::move(c));
        for (auto& c : conformance::virtualLightCases()) cases.push_back(std::move(c));
        for (auto& c : conformance::virtualLightingCases()) cases.push_back(std::move(c));
        for (auto& c : conformance::realWorldCases()) cases.push_back(std::move(c));
        for (auto& c : conformance::fireCases()) cases.push_back(std::move(c));
        if (list) {
            for (const auto& c : cases) std::printf("%s\n", c.name.c_str());
            return 0;
        }
        std::regex pattern;
        try {
            pattern = std::regex(filter.empty() ? ".*" : filter);
        } catch (const std::regex_error& error) {
            throw CLI::ValidationError("--case", "'" + filter + "' is not a regular expression: " + error.what());
        }
        std::vector<const conformance::ConformanceCase*> chosen;
        for (const auto& c : cases) {
            if (std::regex_search(c.name, pattern)) chosen.push_back(&c);
        }
        if (chosen.empty()) throw CLI::ValidationError("--case", "'" + filter + "' matches none of the cases (--list shows them)");
        {
            // Once up front, so that a device that does not exist is one message, not every case failing.
            vk::ContextOptions options;
            options.device = device;
            options.applicationName = "phantom-conformance";
            options.pushDescriptors = !noPushDescriptors;
            vk::Context check(options);
        }
        std::vector<Outcome> outcomes;
        for (const conformance::ConformanceCase* chosenCase : chosen) {
            const conformance::ConformanceCase& c = *chosenCase;
            Outcome o = runCase(c, device, !noPushDescriptors);
            if (outcomes.empty() && !o.device.empty()) std::printf("device: %s\n", o.device.c_str());
            std::printf("%-40s %s  error %-10g tolerance %-8g %.2fs  %s%s%s\n", o.name.c_str(),
                        o.passed ? "PASS" : "FAIL", o.result.error, o.result.tolerance, o.seconds,
                        o.result.detail.c_str(), o.failure.empty() ? "" : "; ", o.failure.c_str());
            std::fflush(stdout);
            outcomes.push_back(std::move(o));
        }
        size_t passed = 0;
        for (const Outcome& o : outcomes) passed += o.passed ? 1 : 0;
        if (!junitPath.empty()) io::writeFileAtomically(junitPath, junit(outcomes, device.empty() ? "default" : device));
        std::printf("%zu passed, %zu failed\n", passed, outcomes.size() - passed);
        if (passed == outcomes.size()) return 0;
        std::fprintf(stderr, "phantom-conformance: %zu of %zu cases failed:", outcomes.size() - passed, outcomes.size());
        for (const Outcome& o : outcomes) {
            if (!o.passed) std::fprintf(stderr, " %s", o.name.c_str());
        }
        std::fprintf(stderr, "\n");
        return apps::kExitRuntimeFailure;
    });
}
