#pragma once
#include "base/bottom.hpp"
