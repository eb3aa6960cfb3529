# The sphdemDictionary utility end to end; OpenFOAM's foamDictionary reads what it wrote.
add_test(NAME sphdemDictionaryEditing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testSphdemDictionary.sh $<TARGET_FILE:sphdemDictionary>)
set_tests_properties(sphdemDictionaryEditing PROPERTIES LABELS utilities)
