abut_add_test_folder(test_lib abut::abut)
