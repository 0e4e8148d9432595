#include "BenchCommon.hpp"
int main() {
    return 0;
}
