#include <iostream>
int main() { std::cout << "depbench\n"; return 0; }
