// brownout diff A.png B.png [--diff-out D.png]
#include <iostream>

#include "common/error.h"
#include "render/image_compare.h"
#include "render/png_writer.h"
#include "tools/cli/cli_args.h"
#include "tools/cli/commands.h"

namespace brownout::tools {
namespace {

const char* kHelp = R"(usage: brownout diff EXPECTED.png ACTUAL.png [options]

Compares two images with the golden-image metric: per pixel d = largest
channel difference (8-bit levels). Prints one line; exits 0 within
tolerance, 1 beyond it, 2 if an image cannot be read.

options:
  --diff-out D.png    write a picture of the differences
  --max-diff N        largest d allowed (default 8)
  --max-fraction F    fraction of pixels allowed with d > 2 (default 0.005)
  --max-mean M        mean d allowed (default 0.5)
)";

}  // namespace

int command_diff(int argc, char** argv) {
  const CliArgs args = parse_cli(argc, argv, 2,
                                 {"--diff-out", "--max-diff", "--max-fraction", "--max-mean"},
                                 {"--help"}, "diff");
  if (args.flag("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (args.positional.size() != 2)
    throw InputError("command line: diff takes two PNG files (see brownout diff --help)");
  render::CompareTolerance tolerance;
  tolerance.max_difference = int(args.integer_option("--max-diff", 0, 255).value_or(8));
  tolerance.max_fraction_above_2 = args.number_option("--max-fraction").value_or(0.005);
  tolerance.max_mean_difference = args.number_option("--max-mean").value_or(0.5);
  // A fraction is in [0, 1]; a mean of 8-bit differences in [0, 255].
  if (!(tolerance.max_fraction_above_2 >= 0 && tolerance.max_fraction_above_2 <= 1))
    throw InputError("command line: --max-fraction: must be in [0, 1] (got " +
                     *args.option("--max-fraction") + ")");
  if (!(tolerance.max_mean_difference >= 0 && tolerance.max_mean_difference <= 255))
    throw InputError("command line: --max-mean: must be in [0, 255] (got " + *args.option("--max-mean") + ")");

  const render::Image a = render::read_png(args.positional[0]);
  const render::Image b = render::read_png(args.positional[1]);
  const render::CompareResult r = render::compare_images(a, b, tolerance);
  std::cout << args.positional[0] << " vs " << args.positional[1] << ": " << r.summary(tolerance)
            << "\n";
  if (const auto out = args.option("--diff-out"))
    render::write_png_atomic(*out, render::difference_image(a, b));
  return r.passed ? 0 : 1;
}

}  // namespace brownout::tools
