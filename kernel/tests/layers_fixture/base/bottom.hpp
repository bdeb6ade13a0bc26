// A header of the bottom layer that includes one above it: what the layer check refuses.
#pragma once
#include "run/top.hpp"
