# The Siconos cases are read with lib/io/lcp_file.hpp.
abut_add_test_folder(test_contact abut_contact abut_io)
