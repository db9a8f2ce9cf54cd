#include "app/Commands.hpp"
namespace cesf::app {
int main(int, char**) { return 0; }
}  // namespace cesf::app
