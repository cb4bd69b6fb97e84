(*============================================================================*)
(* t35_io: the I/O of the golden driver and the point generator.              *)
(*                                                                            *)
(*  - LOAD_MD: reads a machine-data file in the small TOML subset of          *)
(*    t35-spec.md par. 3 (README.md, "Machine data: the TOML subset"), fills  *)
(*    a TTRAN, runs TRAFO_INIT35, SET_LIMITS35 and SET_ZERO35 on one KIN.    *)
(*    Every error                                                             *)
(*    prints "FILE:LINE: KEY: WHAT" on stderr and ends the program with       *)
(*    exit code 2.                                                            *)
(*  - FMT_R / PARSE_R: the CSV number format, [-]D.DDDDDDDDDDDDDDDDE[+-]DDD   *)
(*    (17 significant digits, Str(X:24) without the leading blank), NaN, Inf, *)
(*    -Inf; reading also accepts NaN/Inf/+Inf/-Inf in any case and plain     *)
(*    decimal numbers.                                                       *)
(*  - SPLIT_CSV, FAIL: small helpers.                                         *)
(*                                                                            *)
(* The unit T35 shadows BYTE, WORD and RESET (seed declarations): this unit   *)
(* uses SHORTINT, SMALLINT and System.Reset where it means FPC's.             *)
(*============================================================================*)
UNIT T35_IO;

{$PACKRECORDS C}

INTERFACE

USES T35;

TYPE
  TFELDER = ARRAY OF ANSISTRING;

  TMD_INFO = RECORD
    NAME :ANSISTRING;        (* [robot] name, '' when absent                *)
    AXES :INTEGER;           (* AXANZ                                       *)
  END;

PROCEDURE FAIL (CONST MSG :ANSISTRING);
FUNCTION FMT_R (X :REAL) :ANSISTRING;
FUNCTION PARSE_R (CONST S :ANSISTRING; VAR X :REAL) :BOOLEAN;
FUNCTION PARSE_I64 (CONST S :ANSISTRING; VAR X :INT64) :BOOLEAN;
FUNCTION SPLIT_CSV (CONST LINE :ANSISTRING) :TFELDER;
FUNCTION VALID_ID (CONST S :ANSISTRING) :BOOLEAN;
PROCEDURE LOAD_MD (CONST PATH :ANSISTRING; KIN :SHORTINT; VAR INFO :TMD_INFO);

IMPLEMENTATION

USES SYSUTILS, MATH;

PROCEDURE FAIL (CONST MSG :ANSISTRING);
BEGIN
  WRITELN (STDERR, MSG);
  HALT (2);
END;

FUNCTION FMT_R (X :REAL) :ANSISTRING;
VAR S :SHORTSTRING;
BEGIN
  IF ISNAN (X) THEN FMT_R := 'NaN'
  ELSE IF ISINFINITE (X) THEN
    BEGIN
      IF X > 0.0 THEN FMT_R := 'Inf' ELSE FMT_R := '-Inf';
    END
  ELSE
    BEGIN
      STR (X:24, S);
      WHILE (LENGTH (S) > 0) AND (S[1] = ' ') DO DELETE (S, 1, 1);
      FMT_R := S;
    END;
END;

(* A decimal number: [+-] (DIGITS [. DIGITS*] | . DIGITS) [(e|E) [+-] DIGITS] *)
FUNCTION DECIMAL_SYNTAX (CONST S :ANSISTRING) :BOOLEAN;
VAR I, N, D1, D2, D3 :INTEGER;
BEGIN
  DECIMAL_SYNTAX := FALSE;
  N := LENGTH (S);
  I := 1;
  IF (I <= N) AND (S[I] IN ['+', '-']) THEN INC (I);
  D1 := 0;
  WHILE (I <= N) AND (S[I] IN ['0'..'9']) DO BEGIN INC (I); INC (D1); END;
  D2 := 0;
  IF (I <= N) AND (S[I] = '.') THEN
    BEGIN
      INC (I);
      WHILE (I <= N) AND (S[I] IN ['0'..'9']) DO BEGIN INC (I); INC (D2); END;
    END;
  IF D1 + D2 = 0 THEN EXIT;
  IF (I <= N) AND (S[I] IN ['e', 'E']) THEN
    BEGIN
      INC (I);
      IF (I <= N) AND (S[I] IN ['+', '-']) THEN INC (I);
      D3 := 0;
      WHILE (I <= N) AND (S[I] IN ['0'..'9']) DO BEGIN INC (I); INC (D3); END;
      IF D3 = 0 THEN EXIT;
    END;
  DECIMAL_SYNTAX := I = N + 1;
END;

FUNCTION PARSE_R (CONST S :ANSISTRING; VAR X :REAL) :BOOLEAN;
VAR L :ANSISTRING;
    CODE :INTEGER;
BEGIN
  PARSE_R := TRUE;
  L := LOWERCASE (S);
  IF L = 'nan' THEN X := NAN
  ELSE IF (L = 'inf') OR (L = '+inf') THEN X := INFINITY
  ELSE IF L = '-inf' THEN X := NEGINFINITY
  ELSE IF DECIMAL_SYNTAX (S) THEN
    BEGIN
      VAL (S, X, CODE);
      IF CODE <> 0 THEN PARSE_R := FALSE;
    END
  ELSE PARSE_R := FALSE;
END;

FUNCTION PARSE_I64 (CONST S :ANSISTRING; VAR X :INT64) :BOOLEAN;
VAR I :INTEGER;
    CODE :LONGINT;
BEGIN
  PARSE_I64 := FALSE;
  IF LENGTH (S) = 0 THEN EXIT;
  I := 1;
  IF S[1] IN ['+', '-'] THEN I := 2;
  IF I > LENGTH (S) THEN EXIT;
  WHILE I <= LENGTH (S) DO
    BEGIN
      IF NOT (S[I] IN ['0'..'9']) THEN EXIT;
      INC (I);
    END;
  VAL (S, X, CODE);
  PARSE_I64 := CODE = 0;
END;

FUNCTION SPLIT_CSV (CONST LINE :ANSISTRING) :TFELDER;
VAR R :TFELDER;
    I, START, K :INTEGER;
BEGIN
  R := NIL;
  K := 1;
  FOR I := 1 TO LENGTH (LINE) DO
    IF LINE[I] = ',' THEN INC (K);
  SETLENGTH (R, K);
  K := 0;
  START := 1;
  FOR I := 1 TO LENGTH (LINE) + 1 DO
    IF (I > LENGTH (LINE)) OR (LINE[I] = ',') THEN
      BEGIN
        R[K] := COPY (LINE, START, I - START);
        INC (K);
        START := I + 1;
      END;
  SPLIT_CSV := R;
END;

FUNCTION VALID_ID (CONST S :ANSISTRING) :BOOLEAN;
VAR I :INTEGER;
BEGIN
  VALID_ID := LENGTH (S) > 0;
  FOR I := 1 TO LENGTH (S) DO
    IF NOT (S[I] IN ['A'..'Z', 'a'..'z', '0'..'9', '_', '.', '+', '-']) THEN
      VALID_ID := FALSE;
END;

(*--------------------------------------------------------------------------*)
(* The TOML subset                                                          *)
(*--------------------------------------------------------------------------*)

CONST
  NKEYS = 30;
  (* section.key, the kind: 'F' float (TOML integer or float), 'I' integer, *)
  (* 'S' string, 'A' array of 3 floats, 'Z' array of 6 floats               *)
  KEYS :ARRAY [1..NKEYS] OF STRING[24] = (
    'robot.name', 'robot.rtyp', 'robot.axes', 'robot.pm_1',
    'arm.l1', 'arm.l2', 'arm.l3', 'arm.l4', 'arm.l5', 'arm.l6', 'arm.l7', 'arm.l8',
    'coupling.f1', 'coupling.f2', 'coupling.f3', 'coupling.f4',
    'base.xyz_mm', 'base.oat_deg',
    'tool.xyz_mm', 'tool.oat_deg', 'tool.zxz_deg',
    'limits.tol_pos_mm', 'limits.eps_wrist', 'limits.eps_axis1_mm', 'limits.eps_axis2_mm',
    'limits.eps_stretched', 'limits.eps_folded', 'limits.eps_ca', 'limits.max_iter',
    'zero.offset_deg');
  KINDS :ARRAY [1..NKEYS] OF CHAR = (
    'S', 'I', 'I', 'I',
    'F', 'F', 'F', 'F', 'F', 'F', 'F', 'F',
    'F', 'F', 'F', 'F',
    'A', 'A',
    'A', 'A', 'A',
    'F', 'F', 'F', 'F', 'F', 'F', 'F', 'I',
    'Z');
  (* as crates/rho3-md: every section but [limits] and [joints] is required, *)
  (* and in them every key but arm.l8; the tool needs oat_deg or zxz_deg     *)
  REQUIRED :ARRAY [1..NKEYS] OF BOOLEAN = (
    TRUE, TRUE, TRUE, TRUE,
    TRUE, TRUE, TRUE, TRUE, TRUE, TRUE, TRUE, FALSE,
    TRUE, TRUE, TRUE, TRUE,
    TRUE, TRUE,
    TRUE, FALSE, FALSE,
    FALSE, FALSE, FALSE, FALSE, FALSE, FALSE, FALSE, FALSE,
    FALSE);

TYPE
  TWERT = RECORD
    GESETZT :BOOLEAN;
    ZEILE :INTEGER;
    F :REAL;
    I :INT64;
    S :ANSISTRING;
    A :ARRAY [1..6] OF REAL;
  END;

VAR
  WERTE :ARRAY [1..NKEYS] OF TWERT;

FUNCTION IS_NAME (CONST S :ANSISTRING) :BOOLEAN;
VAR I :INTEGER;
BEGIN
  IS_NAME := LENGTH (S) > 0;
  FOR I := 1 TO LENGTH (S) DO
    IF NOT (S[I] IN ['A'..'Z', 'a'..'z', '0'..'9', '_', '-']) THEN IS_NAME := FALSE;
END;

(* A TOML float: [+-] DIGITS [. DIGITS] [(e|E) [+-] DIGITS]                 *)
FUNCTION TOML_FLOAT_SYNTAX (CONST S :ANSISTRING) :BOOLEAN;
VAR I, N, D :INTEGER;
BEGIN
  TOML_FLOAT_SYNTAX := FALSE;
  N := LENGTH (S);
  I := 1;
  IF (I <= N) AND (S[I] IN ['+', '-']) THEN INC (I);
  D := 0;
  WHILE (I <= N) AND (S[I] IN ['0'..'9']) DO BEGIN INC (I); INC (D); END;
  IF D = 0 THEN EXIT;
  IF (I <= N) AND (S[I] = '.') THEN
    BEGIN
      INC (I);
      D := 0;
      WHILE (I <= N) AND (S[I] IN ['0'..'9']) DO BEGIN INC (I); INC (D); END;
      IF D = 0 THEN EXIT;
    END;
  IF (I <= N) AND (S[I] IN ['e', 'E']) THEN
    BEGIN
      INC (I);
      IF (I <= N) AND (S[I] IN ['+', '-']) THEN INC (I);
      D := 0;
      WHILE (I <= N) AND (S[I] IN ['0'..'9']) DO BEGIN INC (I); INC (D); END;
      IF D = 0 THEN EXIT;
    END;
  TOML_FLOAT_SYNTAX := I = N + 1;
END;

(* A TOML number: integer [+-]DIGITS, float, inf, nan                        *)
FUNCTION TOML_NUMBER (CONST S :ANSISTRING; VAR X :REAL; VAR IS_INT :BOOLEAN;
                      VAR IV :INT64) :BOOLEAN;
VAR L :ANSISTRING;
BEGIN
  TOML_NUMBER := TRUE;
  IS_INT := FALSE;
  L := S;
  IF (L = 'inf') OR (L = '+inf') THEN X := INFINITY
  ELSE IF L = '-inf' THEN X := NEGINFINITY
  ELSE IF (L = 'nan') OR (L = '+nan') OR (L = '-nan') THEN X := NAN
  ELSE IF PARSE_I64 (L, IV) THEN
    BEGIN
      IS_INT := TRUE;
      X := IV;
    END
  ELSE IF TOML_FLOAT_SYNTAX (L) THEN
    TOML_NUMBER := PARSE_R (L, X)
  ELSE TOML_NUMBER := FALSE;
END;

(* The line without its comment (a # outside a string)                      *)
FUNCTION STRIP_COMMENT (CONST S :ANSISTRING) :ANSISTRING;
VAR I :INTEGER;
    IN_STR :BOOLEAN;
BEGIN
  IN_STR := FALSE;
  FOR I := 1 TO LENGTH (S) DO
    BEGIN
      IF S[I] = '"' THEN IN_STR := NOT IN_STR
      ELSE IF (S[I] = '#') AND NOT IN_STR THEN
        BEGIN
          STRIP_COMMENT := COPY (S, 1, I - 1);
          EXIT;
        END;
    END;
  STRIP_COMMENT := S;
END;

PROCEDURE LOAD_MD (CONST PATH :ANSISTRING; KIN :SHORTINT; VAR INFO :TMD_INFO);
VAR F :TEXT;
    LINE, SECTION, KEY, FULL, VALUE, PFX :ANSISTRING;
    LNO, I, K, EQ, CODE, NA :INTEGER;
    X :REAL;
    IS_INT, SKIP :BOOLEAN;
    IV :INT64;
    PARTS :TFELDER;
    SEEN :ARRAY [1..16] OF ANSISTRING;
    NSEEN :INTEGER;
    TRAN :TTRAN;
    LIM :TLIMITS35;
    ZERO :TZERO35;
    R :TDREH_MATRIX;
    OO, AA, TT :REAL;
    SING :BOOLEAN;

  PROCEDURE ERR (CONST WHAT :ANSISTRING);
  VAR M :ANSISTRING;
  BEGIN
    M := PATH;
    IF LNO > 0 THEN M := M + ':' + INTTOSTR (LNO);
    IF FULL <> '' THEN M := M + ': ' + FULL;
    FAIL (M + ': ' + WHAT);
  END;

  FUNCTION IDX (CONST NAME :ANSISTRING) :INTEGER;
  VAR J :INTEGER;
  BEGIN
    IDX := 0;
    FOR J := 1 TO NKEYS DO
      IF KEYS[J] = NAME THEN IDX := J;
  END;

  FUNCTION FV (CONST NAME :ANSISTRING; DEF :REAL) :REAL;
  BEGIN
    IF WERTE[IDX (NAME)].GESETZT THEN FV := WERTE[IDX (NAME)].F ELSE FV := DEF;
  END;

  FUNCTION AV (CONST NAME :ANSISTRING; J :INTEGER) :REAL;
  BEGIN
    IF WERTE[IDX (NAME)].GESETZT THEN AV := WERTE[IDX (NAME)].A[J] ELSE AV := 0.0;
  END;

  FUNCTION BYTE_OF (CONST NAME :ANSISTRING) :SHORTINT;
  VAR W :INT64;
  BEGIN
    W := WERTE[IDX (NAME)].I;
    IF (W < -128) OR (W > 127) THEN
      BEGIN
        LNO := WERTE[IDX (NAME)].ZEILE;
        FULL := NAME;
        ERR ('value ' + INTTOSTR (W) + ' out of range');
      END;
    BYTE_OF := W;
  END;

BEGIN
  FOR I := 1 TO NKEYS DO
    BEGIN
      WERTE[I].GESETZT := FALSE;
      WERTE[I].S := '';
    END;
  FOR I := 1 TO 16 DO SEEN[I] := '';
  NSEEN := 0;
  LNO := 0;
  FULL := '';
  IF NOT FILEEXISTS (PATH) THEN FAIL (PATH + ': machine-data file not found');
  ASSIGN (F, PATH);
  SYSTEM.RESET (F);
  SECTION := '';
  SKIP := FALSE;
  WHILE NOT EOF (F) DO
  BEGIN
    READLN (F, LINE);
    INC (LNO);
    FULL := '';
    LINE := TRIM (STRIP_COMMENT (LINE));
    IF LINE = '' THEN CONTINUE;
    IF LINE[1] = '[' THEN
      BEGIN
        IF (LENGTH (LINE) < 3) OR (LINE[LENGTH (LINE)] <> ']') OR (LINE[2] = '[') THEN
          ERR ('bad section header "' + LINE + '"');
        SECTION := TRIM (COPY (LINE, 2, LENGTH (LINE) - 2));
        FULL := SECTION;
        FOR I := 1 TO NSEEN DO
          IF SEEN[I] = SECTION THEN ERR ('duplicate section');
        IF NSEEN < 16 THEN BEGIN INC (NSEEN); SEEN[NSEEN] := SECTION; END;
        (* [joints] and its sub-tables, and the motion layer's [dynamics], are ignored *)
        SKIP := (SECTION = 'joints') OR (COPY (SECTION, 1, 7) = 'joints.')
             OR (SECTION = 'dynamics');
        IF NOT SKIP AND NOT ((SECTION = 'robot') OR (SECTION = 'arm')
             OR (SECTION = 'coupling') OR (SECTION = 'base') OR (SECTION = 'tool')
             OR (SECTION = 'limits') OR (SECTION = 'zero')) THEN
          ERR ('unknown section');
        CONTINUE;
      END;
    IF SKIP THEN CONTINUE;
    EQ := POS ('=', LINE);
    IF EQ = 0 THEN ERR ('expected "key = value", got "' + LINE + '"');
    KEY := TRIM (COPY (LINE, 1, EQ - 1));
    VALUE := TRIM (COPY (LINE, EQ + 1, LENGTH (LINE)));
    FULL := SECTION + '.' + KEY;
    IF SECTION = '' THEN FULL := KEY;
    IF NOT IS_NAME (KEY) THEN ERR ('bad key');
    IF SECTION = '' THEN ERR ('key outside a section');
    K := IDX (FULL);
    IF (K = 0) OR (KINDS[K] = '-') THEN ERR ('unknown key');
    IF WERTE[K].GESETZT THEN ERR ('duplicate key');
    WERTE[K].ZEILE := LNO;
    CASE KINDS[K] OF
      'S' : BEGIN
              IF (LENGTH (VALUE) < 2) OR (VALUE[1] <> '"') OR (VALUE[LENGTH (VALUE)] <> '"')
                 OR (POS ('"', COPY (VALUE, 2, LENGTH (VALUE) - 2)) <> 0)
                 OR (POS ('\', VALUE) <> 0) THEN
                ERR ('expected a string "..." (no escapes)');
              WERTE[K].S := COPY (VALUE, 2, LENGTH (VALUE) - 2);
            END;
      'I' : BEGIN
              IF NOT TOML_NUMBER (VALUE, X, IS_INT, IV) OR NOT IS_INT THEN
                ERR ('expected an integer, got "' + VALUE + '"');
              WERTE[K].I := IV;
            END;
      'F' : BEGIN
              IF NOT TOML_NUMBER (VALUE, X, IS_INT, IV) THEN
                ERR ('expected a number, got "' + VALUE + '"');
              WERTE[K].F := X;
            END;
      'A', 'Z' :
            BEGIN
              IF KINDS[K] = 'A' THEN NA := 3 ELSE NA := 6;
              IF (LENGTH (VALUE) < 2) OR (VALUE[1] <> '[') OR (VALUE[LENGTH (VALUE)] <> ']') THEN
                ERR ('expected an array of ' + INTTOSTR (NA) + ' numbers');
              PARTS := SPLIT_CSV (COPY (VALUE, 2, LENGTH (VALUE) - 2));
              IF LENGTH (PARTS) <> NA THEN ERR ('expected ' + INTTOSTR (NA) + ' numbers');
              FOR I := 0 TO NA - 1 DO
                BEGIN
                  IF NOT TOML_NUMBER (TRIM (PARTS[I]), X, IS_INT, IV) THEN
                    ERR ('expected a number, got "' + TRIM (PARTS[I]) + '"');
                  WERTE[K].A[I + 1] := X;
                END;
            END;
    END;
    WERTE[K].GESETZT := TRUE;
  END;
  CLOSE (F);

  LNO := 0;
  FOR I := 1 TO NKEYS DO
    IF REQUIRED[I] AND NOT WERTE[I].GESETZT THEN
      BEGIN
        FULL := KEYS[I];
        ERR ('missing');
      END;
  IF WERTE[IDX ('tool.oat_deg')].GESETZT AND WERTE[IDX ('tool.zxz_deg')].GESETZT THEN
    BEGIN
      LNO := WERTE[IDX ('tool.zxz_deg')].ZEILE;
      FULL := 'tool.zxz_deg';
      ERR ('give either oat_deg or zxz_deg, not both');
    END;
  IF NOT WERTE[IDX ('tool.oat_deg')].GESETZT AND NOT WERTE[IDX ('tool.zxz_deg')].GESETZT THEN
    BEGIN
      FULL := 'tool.oat_deg or tool.zxz_deg';
      ERR ('missing');
    END;

  FILLCHAR (TRAN, SIZEOF (TRAN), 0);
  TRAN.RTYP := BYTE_OF ('robot.rtyp');
  TRAN.RESERV2_BYTE := BYTE_OF ('robot.axes');
  TRAN.RESERV1_BYTE := BYTE_OF ('robot.pm_1');
  PFX := 'arm.l';
  FOR I := 1 TO 8 DO
    TRAN.ACHS_LANG.VEC[I] := FV (PFX + INTTOSTR (I), 0.0);
  PFX := 'coupling.f';
  FOR I := 1 TO 4 DO
    TRAN.KOPPL_FAKTOR.VEC[I] := FV (PFX + INTTOSTR (I), 0.0);
  FOR I := 1 TO 3 DO
    BEGIN
      TRAN.RK_OFFSET[I] := AV ('base.xyz_mm', I);
      TRAN.RK_OFFSET[I + 3] := AV ('base.oat_deg', I);
      TRAN.FLANSCH_KORR[I] := AV ('tool.xyz_mm', I);
      TRAN.FLANSCH_KORR[I + 3] := AV ('tool.oat_deg', I);
    END;
  IF WERTE[IDX ('tool.zxz_deg')].GESETZT THEN
    BEGIN
      (* The report's tool angles: R = Rz(NUT)*Rx(PREC)*Rz(OBR), converted  *)
      (* to O, A, T near 0 with EPS_CA of [limits] (default DEFAULT_EPS_CA), *)
      (* as rho3-md zxz_to_oat_deg does. Like rho3-md (validate.rs), angles *)
      (* beyond the input domain are refused first: the trigonometry is only  *)
      (* defined for the domain (T35_MATH, README.md "Portable math").       *)
      FOR I := 1 TO 3 DO
        IF NOT (ABS (AV ('tool.zxz_deg', I)) <= ANGLE_MAX_DEG) THEN
          BEGIN
            LNO := WERTE[IDX ('tool.zxz_deg')].ZEILE;
            FULL := 'tool.zxz_deg';
            ERR ('outside the input domain (|angle| <= 1e6 degrees)');
          END;
      R := ROT_ZXZ (AV ('tool.zxz_deg', 1) * DEG_TO_RAD,
                    AV ('tool.zxz_deg', 2) * DEG_TO_RAD,
                    AV ('tool.zxz_deg', 3) * DEG_TO_RAD);
      IF NOT OAT_FROM_ROT (R, 0.0, 0.0, 0.0, FV ('limits.eps_ca', DEFAULT_EPS_CA),
                           OO, AA, TT, SING) THEN
        BEGIN
          LNO := WERTE[IDX ('tool.zxz_deg')].ZEILE;
          FULL := 'tool.zxz_deg';
          ERR ('not a rotation');
        END;
      TRAN.FLANSCH_KORR[4] := OO * RAD_TO_DEG;
      TRAN.FLANSCH_KORR[5] := AA * RAD_TO_DEG;
      TRAN.FLANSCH_KORR[6] := TT * RAD_TO_DEG;
    END;

  TRAFO_INIT35 (TRAN, KIN);
  IF TRANS_ERR <> 0 THEN
    FAIL (PATH + ': TRAFO_INIT35 rejected the machine data, TRANS_ERR '
          + INTTOSTR (TRANS_ERR));

  LIM.TOL_POS := FV ('limits.tol_pos_mm', DEFAULT_TOL_POS);
  LIM.EPS_WRIST := FV ('limits.eps_wrist', DEFAULT_EPS_WRIST);
  LIM.EPS_AXIS1 := FV ('limits.eps_axis1_mm', DEFAULT_EPS_AXIS1);
  LIM.EPS_AXIS2 := FV ('limits.eps_axis2_mm', DEFAULT_EPS_AXIS2);
  LIM.EPS_AUSGESTRECKT := FV ('limits.eps_stretched', DEFAULT_EPS_AUSGESTRECKT);
  LIM.EPS_EINGEKLAFFT := FV ('limits.eps_folded', DEFAULT_EPS_EINGEKLAFFT);
  LIM.EPS_CA := FV ('limits.eps_ca', DEFAULT_EPS_CA);
  IF WERTE[IDX ('limits.max_iter')].GESETZT THEN
    BEGIN
      IV := WERTE[IDX ('limits.max_iter')].I;
      IF (IV < 1) OR (IV > MAX_ITER_LIMIT) THEN
        FAIL (PATH + ': limits.max_iter: ' + INTTOSTR (IV) + ' outside 1..'
              + INTTOSTR (MAX_ITER_LIMIT));
      LIM.MAX_ITER := IV;
    END
  ELSE LIM.MAX_ITER := DEFAULT_MAX_ITER;
  CODE := SET_LIMITS35 (LIM, KIN);
  IF CODE <> 0 THEN
    FAIL (PATH + ': [limits] rejected, code ' + INTTOSTR (CODE));

  (* [zero] offset_deg, default all 0 *)
  FOR I := 1 TO 6 DO
    ZERO[I] := AV ('zero.offset_deg', I);
  CODE := SET_ZERO35 (ZERO, KIN);
  IF CODE <> 0 THEN
    FAIL (PATH + ': [zero] rejected, code ' + INTTOSTR (CODE));

  INFO.NAME := WERTE[IDX ('robot.name')].S;
  INFO.AXES := TRAN.RESERV2_BYTE;
END;

END.
