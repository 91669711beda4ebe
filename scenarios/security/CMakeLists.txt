# DDS Security credentials for secure runs: `plume keys` (keys_command.cpp).
find_package(OpenSSL REQUIRED)  # libcrypto makes the CA, keys, certificates and S/MIME signatures
add_library(plume_security STATIC security_documents.cpp key_maker.cpp keys_command.cpp)
target_link_libraries(plume_security PUBLIC plume_scenarios PRIVATE plume_components OpenSSL::Crypto CLI11::CLI11 plume_warnings)
