te_add_module(config
  SOURCES
    NumberText.cpp      # doubles to and from text (from_chars/to_chars on strtod)
    Value.cpp           # Value, scalar syntax (Scalar.hpp)
    Lexer.cpp           # .plf tokens
    Parser.cpp          # tokens -> tree
    Diagnostic.cpp      # file:line:column messages with a quoted line
    Suggest.cpp         # "did you mean" by edit distance
    ParameterList.cpp   # the tree: load, merge, set, overrides, toPlf
    ParameterListGet.cpp  # typed get<T>
    Schema.cpp          # declarations, defaults, validation
    SchemaRules.cpp     # what one parameter accepts
    SchemaDocs.cpp      # defaultsText(), markdown()
    Binder.cpp          # describe(Binder&, Options&): declare, read, store
  PUBLIC_LIBS thirdeye::core)
