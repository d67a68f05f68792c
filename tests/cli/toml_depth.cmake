# Issue 14, defect 5.4: a scene whose key has 60 000 dotted parts, or whose [a.a.….a] header has, used to
# overflow toml++'s recursion (a segfault in Release). core/toml_guard.h bounds the depth first: exit 2
# with a one-line error at the key. The files (120 KB each) are written at configure time.
string(REPEAT "a." 59999 deep_key)
set(deep_dir ${CMAKE_CURRENT_BINARY_DIR}/toml_depth)
file(WRITE ${deep_dir}/deep_key.toml "site = \"st-vitus\"\n${deep_key}a = 1\n")
file(WRITE ${deep_dir}/deep_header.toml "site = \"st-vitus\"\n[${deep_key}a]\nx = 1\n")
vitrail_cli_test(cli_scene_deep_dotted_key ARGS inspect ${deep_dir}/deep_key.toml RC 2
                 STDERR "deep_key\\.toml:2:[0-9]+: the document nests deeper than 64 levels")
vitrail_cli_test(cli_scene_deep_header ARGS inspect ${deep_dir}/deep_header.toml RC 2
                 STDERR "deep_header\\.toml:2:[0-9]+: the document nests deeper than 64 levels")
