// The Boost.Test main of verification_tests (shared library: BOOST_TEST_DYN_LINK).
#ifndef BOOST_TEST_DYN_LINK
#define BOOST_TEST_DYN_LINK
#endif
#define BOOST_TEST_MODULE slamsph verification
#include <boost/test/unit_test.hpp>
