// Pin-cushion 2-D PSD (multiple-access paper, eqs. 1-2). A light spot at
// (x, y) mm (origin: PSD centre) splits its photocurrent over the anodes as
//   u = 2x/Lx, v = 2y/Ly,
//   X1 = (1-u)(1-v)/4, X2 = (1+u)(1+v)/4, Y1 = (1+u)(1-v)/4, Y2 = (1-u)(1+v)/4,
// which eqs. 1-2 invert exactly. Channel order: X1, X2, Y1, Y2.
#pragma once

namespace vlp::sim {

enum Anode { kX1 = 0, kX2 = 1, kY1 = 2, kY2 = 3 };

template <class T>
void PinCushionSplit(const T& x_mm, const T& y_mm, const T& length_x_mm, const T& length_y_mm,
                     T share[4]) {
  const T u = T(2) * x_mm / length_x_mm;
  const T v = T(2) * y_mm / length_y_mm;
  share[kX1] = (T(1) - u) * (T(1) - v) / T(4);
  share[kX2] = (T(1) + u) * (T(1) + v) / T(4);
  share[kY1] = (T(1) + u) * (T(1) - v) / T(4);
  share[kY2] = (T(1) - u) * (T(1) + v) / T(4);
}

// Eqs. 1-2: impact point from the four anode amplitudes.
template <class T>
void ImpactFromCurrents(const T current[4], const T& length_x_mm, const T& length_y_mm, T* x_mm,
                        T* y_mm) {
  const T sum = current[kX1] + current[kX2] + current[kY1] + current[kY2];
  *x_mm = length_x_mm / T(2) * ((current[kX2] + current[kY1]) - (current[kX1] + current[kY2])) / sum;
  *y_mm = length_y_mm / T(2) * ((current[kX2] + current[kY2]) - (current[kX1] + current[kY1])) / sum;
}

// True if the spot lies on the active area.
template <class T>
bool OnPsd(const T& x_mm, const T& y_mm, const T& length_x_mm, const T& length_y_mm) {
  return x_mm >= -length_x_mm / T(2) && x_mm <= length_x_mm / T(2) && y_mm >= -length_y_mm / T(2) &&
         y_mm <= length_y_mm / T(2);
}

}  // namespace vlp::sim
