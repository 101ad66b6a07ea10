# Compiles every .java file under SRC_DIR into CLASSES_DIR (the list is only known after lcm-gen ran).
file(GLOB_RECURSE sources ${SRC_DIR}/*.java)
execute_process(
  COMMAND ${JAVAC} -nowarn -source 8 -target 8 -cp ${LCM_JAR} -d ${CLASSES_DIR} ${sources}
  RESULT_VARIABLE rc ERROR_VARIABLE err)
# javac warns that -source 8 is obsolete; only a non-zero exit is a failure.
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "javac failed: ${err}")
endif()
