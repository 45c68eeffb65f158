// marblebot-fuzzy-plot: PNG plots of a FuzzyLite engine, made from the .fll itself (so
// the documentation always shows what the controller runs): one plot per variable with
// every term's membership function, and control surfaces over a pair of inputs.
// Rendering is gnuplot's (pngcairo); the data are written inline into its script.
#include <fl/Headers.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/cli.h"
#include "common/input_error.h"
#include "common/log.h"
#include "control/fuzzy_engine.h"

namespace mb = marblebot;
namespace fs = std::filesystem;

namespace {

constexpr const char* kName = "marblebot-fuzzy-plot";

void runGnuplot(const std::string& script) {
  FILE* pipe = ::popen("gnuplot", "w");
  if (!pipe) throw std::runtime_error("cannot start gnuplot (install gnuplot-nox)");
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = ::pclose(pipe);
  if (status != 0)
    throw std::runtime_error("gnuplot failed (status " + std::to_string(status) + ")");
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string header(const fs::path& png, int w, int h) {
  std::ostringstream g;
  g << "set terminal pngcairo size " << w << "," << h << " font 'Sans,10'\n"
    << "set output " << quoted(png.string()) << "\nset grid\nset key below\n";
  return g.str();
}

// One PNG per input variable: every term's membership over the variable's range.
void plotInput(const fl::InputVariable& v, const fs::path& out) {
  std::ostringstream g;
  g << header(out, 900, 460);
  g << "set title " << quoted("input " + v.getName() + ": " + v.getDescription()) << " noenhanced\n"
    << "set xrange [" << v.getMinimum() << ":" << v.getMaximum() << "]\nset yrange [-0.02:1.05]\n"
    << "set ylabel 'membership'\nset xlabel " << quoted(v.getName()) << " noenhanced\n";
  const int samples = 600;
  for (std::size_t t = 0; t < v.numberOfTerms(); ++t) {
    g << "$t" << t << " << EOD\n";
    for (int i = 0; i <= samples; ++i) {
      const double x = v.getMinimum() + (v.getMaximum() - v.getMinimum()) * i / samples;
      g << x << " " << v.getTerm(t)->membership(x) << "\n";
    }
    g << "EOD\n";
  }
  g << "plot ";
  for (std::size_t t = 0; t < v.numberOfTerms(); ++t) {
    const fl::Term* term = v.getTerm(t);
    g << (t ? ", " : "") << "$t" << t << " with lines lw 2 title "
      << quoted(term->getName() + " (" + term->className() + " " + term->parameters() + ")")
      << " noenhanced";
  }
  g << "\n";
  runGnuplot(g.str());
}

// Output terms: Sugeno constants as impulses, anything else as a curve.
void plotOutput(const fl::OutputVariable& v, const fs::path& out) {
  std::ostringstream g;
  g << header(out, 900, 400);
  g << "set title "
    << quoted("output " + v.getName() + ": " + v.getDescription() + " (" +
              v.getDefuzzifier()->className() + ")")
    << " noenhanced\nset xrange [" << v.getMinimum() - 0.05 * (v.getMaximum() - v.getMinimum())
    << ":" << v.getMaximum() + 0.05 * (v.getMaximum() - v.getMinimum())
    << "]\nset yrange [0:1.15]\n"
    << "set xlabel " << quoted(v.getName()) << " noenhanced\nset ylabel 'rule consequent'\n";
  std::ostringstream plots;
  for (std::size_t t = 0; t < v.numberOfTerms(); ++t) {
    const fl::Term* term = v.getTerm(t);
    g << "$t" << t << " << EOD\n";
    if (const auto* c = dynamic_cast<const fl::Constant*>(term)) {
      g << c->getValue() << " 1\nEOD\n";
      plots << (t ? ", " : "") << "$t" << t << " with impulses lw 3 title "
            << quoted(term->getName() + " = " + fl::Op::str(c->getValue())) << " noenhanced";
    } else {
      for (int i = 0; i <= 400; ++i) {
        const double x = v.getMinimum() + (v.getMaximum() - v.getMinimum()) * i / 400;
        g << x << " " << term->membership(x) << "\n";
      }
      g << "EOD\n";
      plots << (t ? ", " : "") << "$t" << t << " with lines lw 2 title " << quoted(term->getName())
            << " noenhanced";
    }
  }
  g << "plot " << plots.str() << "\n";
  runGnuplot(g.str());
}

struct Surface {
  std::string x, y, output;
};

Surface parseSurface(const std::string& spec) {
  Surface s;
  std::stringstream in(spec);
  if (!std::getline(in, s.x, ':') || !std::getline(in, s.y, ':') ||
      !std::getline(in, s.output, ':')) {
    throw mb::InputError("--surface", "", "expected X:Y:OUTPUT, got '" + spec + "'");
  }
  return s;
}

// The engine's output over a grid of two inputs, the others fixed (or tied to x or y).
void plotSurface(fl::Engine& engine, const Surface& s,
                 const std::map<std::string, std::string>& fixed, const fs::path& out) {
  fl::InputVariable* vx = engine.getInputVariable(s.x);
  fl::InputVariable* vy = engine.getInputVariable(s.y);
  fl::OutputVariable* vo = engine.getOutputVariable(s.output);
  std::ostringstream caption;
  for (const auto& [name, value] : fixed) {
    if (name != s.x && name != s.y) caption << name << "=" << value << " ";
  }
  std::ostringstream g;
  g << header(out, 900, 650) << "set title "
    << quoted(s.output + " over " + s.x + " x " + s.y + "\\n" + caption.str())
    << " noenhanced\nset xlabel " << quoted(s.x) << " noenhanced\nset ylabel " << quoted(s.y)
    << " noenhanced\nset cblabel " << quoted(s.output) << " noenhanced\n"
    << "set tmargin 4\nset view map\nset pm3d map interpolate 0,0\nset palette rgb 33,13,10\n"
    << "set xrange [" << vx->getMinimum() << ":" << vx->getMaximum() << "]\n"
    << "set yrange [" << vy->getMinimum() << ":" << vy->getMaximum() << "]\n"
    << "set contour base\nset cntrparam levels 8\nunset clabel\n$d << EOD\n";
  const int n = 80;
  for (int i = 0; i <= n; ++i) {
    const double x = vx->getMinimum() + (vx->getMaximum() - vx->getMinimum()) * i / n;
    for (int j = 0; j <= n; ++j) {
      const double y = vy->getMinimum() + (vy->getMaximum() - vy->getMinimum()) * j / n;
      for (const auto& [name, value] : fixed) {
        if (name == s.x || name == s.y) continue;  // the axes win over --set
        const double v = value == s.x ? x : value == s.y ? y : std::stod(value);
        engine.getInputVariable(name)->setValue(v);
      }
      vx->setValue(x);
      vy->setValue(y);
      engine.process();
      g << x << " " << y << " " << vo->getValue() << "\n";
    }
    g << "\n";
  }
  g << "EOD\nsplot $d using 1:2:3 with pm3d notitle, $d using 1:2:3 with lines lc rgb 'black' "
       "nosurface notitle\n";
  runGnuplot(g.str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "marblebot-fuzzy-plot: plots a FuzzyLite .fll engine with gnuplot: one PNG per\n"
      "variable (every term's membership function; Sugeno constants as impulses),\n"
      "<out>/<engine>_<variable>.png, and control surfaces <engine>_surface_<output>.png."};
  std::string engine_path;
  std::string out_dir = ".";
  std::vector<std::string> surfaces;
  std::vector<std::string> sets;
  app.add_option("engine", engine_path, "the .fll file")->required();
  app.add_option("--out", out_dir, "output folder (created)");
  app.add_option("--surface", surfaces,
                 "X:Y:OUTPUT control surface over inputs X and Y (repeatable)");
  app.add_option("--set", sets,
                 "NAME=VALUE fixes another input for the surfaces; VALUE may name X or Y to tie "
                 "the input to it (repeatable)");
  return mb::runMain(kName, app, argc, argv, [&] {
    auto engine = marblebot::control::loadFllEngine(engine_path);
    std::map<std::string, std::string> fixed;
    for (const auto& s : sets) {
      const auto eq = s.find('=');
      if (eq == std::string::npos)
        throw mb::InputError("--set", "", "expected NAME=VALUE, got '" + s + "'");
      const std::string name = s.substr(0, eq);
      if (!engine->hasInputVariable(name))
        throw mb::InputError(engine_path, "InputVariable: " + name, "no such input (--set)");
      fixed[name] = s.substr(eq + 1);
    }
    fs::create_directories(out_dir);
    const std::string stem = fs::path(engine_path).stem().string();
    int written = 0;
    for (std::size_t i = 0; i < engine->numberOfInputVariables(); ++i, ++written) {
      const auto* v = engine->getInputVariable(i);
      plotInput(*v, fs::path(out_dir) / (stem + "_" + v->getName() + ".png"));
    }
    for (std::size_t i = 0; i < engine->numberOfOutputVariables(); ++i, ++written) {
      const auto* v = engine->getOutputVariable(i);
      plotOutput(*v, fs::path(out_dir) / (stem + "_" + v->getName() + ".png"));
    }
    for (const auto& spec : surfaces) {
      const Surface s = parseSurface(spec);
      for (const auto& name : {s.x, s.y}) {
        if (!engine->hasInputVariable(name))
          throw mb::InputError(engine_path, "InputVariable: " + name, "no such input (--surface)");
      }
      if (!engine->hasOutputVariable(s.output))
        throw mb::InputError(engine_path, "OutputVariable: " + s.output,
                             "no such output (--surface)");
      for (std::size_t i = 0; i < engine->numberOfInputVariables(); ++i) {
        const auto& name = engine->getInputVariable(i)->getName();
        if (name != s.x && name != s.y && !fixed.count(name)) {
          throw mb::InputError("--set", name, "the surface needs a value for this input");
        }
      }
      plotSurface(
          *engine, s, fixed,
          fs::path(out_dir) / (stem + "_surface_" + s.x + "_" + s.y + "_" + s.output + ".png"));
      ++written;
    }
    mb::logInfo("wrote ", written, " plots to ", out_dir);
    return mb::kExitOk;
  });
}
