# The 1-D chains of grains between two walls (`pscreep chain`): oedometric and isostatic
# loading, creep by the chosen rate law. Depends on common/ and the laws.
add_library(pscreep_chain STATIC grain_chain.cc chain_creep.cc chain_command.cc)
target_link_libraries(pscreep_chain PUBLIC ${PSCREEP_LAWS} pscreep_common)
pscreep_setup_target(pscreep_chain)
