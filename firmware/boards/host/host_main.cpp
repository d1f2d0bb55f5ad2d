// The host board's entry: keeps argv for board::ConfigText(), then runs the
// firmware as every board does.
#include "firmware_main.h"

namespace vlp::firmware::board {
void SetCommandLine(int argc, char** argv);
}

int main(int argc, char** argv) {
  vlp::firmware::board::SetCommandLine(argc, argv);
  vlp::firmware::FirmwareMain();
}
