// The original design's example, unchanged once M is defined: forward
// kinematics and the space Jacobian of a 3-joint chain. M is the home configuration of
// the reference's FKinSpace docstring example. Prints T_end and the Jacobian to 8 decimals;
// expected.txt holds the reference's (modern_robotics 1.1.1) numbers for comparison.
#include <modern_robotics/modern_robotics.hpp>

#include <iomanip>
#include <iostream>

int main() {
  arma::mat M = {{-1, 0, 0, 0},
                 {0, 1, 0, 6},
                 {0, 0, -1, 2},
                 {0, 0, 0, 1}};

  arma::mat Slist = {{0, 0, 0, 0, 0, 0},
                     {0, 1, 1, 0, 0, 0},
                     {1, 0, 0, 0, 0, 1}};
  Slist = Slist.t();
  arma::vec theta = {0.1, 0.2, 0.3};
  arma::mat T_end = mr::FKinSpace(M, Slist, theta);
  arma::mat Jacobian = mr::JacobianSpace(Slist, theta);

  std::cout << std::fixed << std::setprecision(8);
  T_end.raw_print(std::cout, "T_end:");
  Jacobian.raw_print(std::cout, "Jacobian:");
  return 0;
}
