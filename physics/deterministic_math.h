#pragma once
// The elementary functions of the physics, with the same bits on every
// x86-64 CPU (docs/model.md, Determinism).
//
// glibc's libm picks its exp, log, pow, sin, cos, ... when a program
// loads, by what the CPU has: on one with FMA it runs variants that round
// differently in the last bit from those it runs on one without. The
// wake and the dust are chaotic, so a last-bit difference in one tip
// position grows into another cloud: the same scene would give other
// clusters on another machine. These call SLEEF's pure-C variants
// (Sleef_*d1_u10purec: plain IEEE double arithmetic without fused
// multiply-adds, within 1.0 ulp; log within 3.5 ulp, erfc within 1.5 ulp),
// the same code on every CPU. sqrt needs no wrapper: IEEE 754 rounds it
// correctly. They cost 2-7x glibc's (exp 12 ns, log 8 ns, pow 78 ns here):
// the loops over every cluster avoid them where they can.

namespace brownout::physics::dmath {

double exp(double x);
double log(double x);
double pow(double x, double y);
double sin(double x);
double cos(double x);
double tan(double x);
double atan(double x);
double atan2(double y, double x);
double erfc(double x);
// x^(1/7) for x >= 0 (the wall jet's inner layer) as e^(ln x / 7): a
// fifth of pow's cost, within a few ulp.
double seventh_root(double x);

}  // namespace brownout::physics::dmath
