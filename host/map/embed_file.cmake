# cmake -DINPUT=file -DOUTPUT=file.cpp -DSYMBOL=kName -DHEADER=name.h -P embed_file.cmake
# Writes OUTPUT defining `const char* const SYMBOL` (the file's bytes) and
# `const size_t SYMBOL##Size` in namespace vlp::map, declared by HEADER.
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" digits)
math(EXPR size "${digits} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
# Lines of 32 bytes, so a compiler error or a diff stays readable.
string(REGEX REPLACE "((0x[0-9a-f][0-9a-f],){32})" "\\1\n" bytes "${bytes}")
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by host/map/embed_file.cmake: do not edit.\n"
  "#include \"${HEADER}\"\n\n"
  "namespace vlp::map {\nnamespace {\nconst unsigned char kBytes[] = {\n${bytes}0x00};\n}  // namespace\n"
  "const char* const ${SYMBOL} = reinterpret_cast<const char*>(kBytes);\n"
  "const size_t ${SYMBOL}Size = ${size};\n}  // namespace vlp::map\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
