#pragma once
// The headers nearly every test includes, compiled once for the whole test folder
// (tests/CMakeLists.txt, "Test files compile ..."): parsing gtest, gmock and GLM again in each
// of the eighty test files was half of their compile time.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>
