#include "physics/deterministic_math.h"

#include <sleef.h>

namespace brownout::physics::dmath {

double exp(double x) { return Sleef_expd1_u10purec(x); }
double log(double x) { return Sleef_logd1_u35purec(x); }  // 2.5x faster than u10
double pow(double x, double y) { return Sleef_powd1_u10purec(x, y); }
double sin(double x) { return Sleef_sind1_u10purec(x); }
double cos(double x) { return Sleef_cosd1_u10purec(x); }
double tan(double x) { return Sleef_tand1_u10purec(x); }
double atan(double x) { return Sleef_atand1_u10purec(x); }
double atan2(double y, double x) { return Sleef_atan2d1_u10purec(y, x); }
double erfc(double x) { return Sleef_erfcd1_u15purec(x); }
double seventh_root(double x) { return x > 0 ? exp(log(x) / 7.0) : x == 0 ? 0.0 : Sleef_powd1_u10purec(x, 1.0 / 7.0); }

}  // namespace brownout::physics::dmath
