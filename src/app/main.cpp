#include "app/Commands.hpp"
int main(int argc, char** argv) { return cesf::app::main(argc, argv); }
