(*============================================================================*)
(* t35_math_check VECTORS.bin: the portable math of T35_MATH against the Rust *)
(* libm crate, bit for bit (issue 14).                                        *)
(*                                                                            *)
(* VECTORS.bin is written by the Rust program math-vectors                    *)
(* (tests/math/vectors.rs): records of five little-endian 64-bit words,      *)
(* function id, x, y, result, second result. Every record is recomputed here *)
(* and its bits compared; NaN results too (same instruction, same payload).  *)
(* Prints the count per function and the first mismatches with their bits;   *)
(* exit code 1 on any mismatch, 2 on a bad file. `make -C pascal_ref         *)
(* math-check` writes the vectors and runs this.                              *)
(*============================================================================*)
PROGRAM T35_MATH_CHECK;

USES MATH, SYSUTILS, T35_MATH;

CONST
  N_FUNC = 9;
  NAMES :ARRAY [0..N_FUNC - 1] OF STRING[8] =
    ('sin', 'cos', 'sincos', 'tan', 'atan', 'atan2', 'acos', 'exp', 'log');
  SHOW_MAX = 20;
  CHUNK = 4096;

TYPE
  TREC = RECORD
    F, X, Y, R1, R2 :QWORD;
  END;

VAR
  INP :FILE;
  BUF :ARRAY [0..CHUNK - 1] OF TREC;
  GOT, I :LONGINT;
  TOTAL, BAD :ARRAY [0..N_FUNC - 1] OF INT64;
  SHOWN, K :LONGINT;
  ALL_BAD :INT64;
  A1, A2 :DOUBLE;
  OK :BOOLEAN;

FUNCTION HX (Q :QWORD) :STRING;
BEGIN
  HX := '$' + INTTOHEX (Q, 16);
END;

BEGIN
  IF PARAMCOUNT <> 1 THEN
    BEGIN
      WRITELN (STDERR, 'usage: t35_math_check VECTORS.bin');
      HALT (2);
    END;
  (* NaN and infinity are inputs here: the FPU must not trap on them. *)
  SETEXCEPTIONMASK ([EXINVALIDOP, EXDENORMALIZED, EXZERODIVIDE, EXOVERFLOW,
                     EXUNDERFLOW, EXPRECISION]);
  ASSIGN (INP, PARAMSTR (1));
  {$I-} RESET (INP, SIZEOF (TREC)); {$I+}
  IF IORESULT <> 0 THEN
    BEGIN
      WRITELN (STDERR, 't35_math_check: ', PARAMSTR (1), ': cannot open');
      HALT (2);
    END;
  FOR K := 0 TO N_FUNC - 1 DO
    BEGIN
      TOTAL[K] := 0;
      BAD[K] := 0;
    END;
  SHOWN := 0;
  REPEAT
    BLOCKREAD (INP, BUF, CHUNK, GOT);
    FOR I := 0 TO GOT - 1 DO
      WITH BUF[I] DO
        BEGIN
          IF F >= N_FUNC THEN
            BEGIN
              WRITELN (STDERR, 't35_math_check: ', PARAMSTR (1), ': function id ', F,
                       ' out of range');
              HALT (2);
            END;
          A2 := 0.0;
          CASE F OF
            0: A1 := LM_SIN (FROM_BITS (X));
            1: A1 := LM_COS (FROM_BITS (X));
            2: LM_SINCOS (FROM_BITS (X), A1, A2);
            3: A1 := LM_TAN (FROM_BITS (X));
            4: A1 := LM_ATAN (FROM_BITS (X));
            5: A1 := LM_ATAN2 (FROM_BITS (Y), FROM_BITS (X));
            6: A1 := LM_ACOS (FROM_BITS (X));
            7: A1 := LM_EXP (FROM_BITS (X));
            8: A1 := LM_LOG (FROM_BITS (X));
          END;
          OK := (TO_BITS (A1) = R1) AND ((F <> 2) OR (TO_BITS (A2) = R2));
          INC (TOTAL[F]);
          IF NOT OK THEN
            BEGIN
              INC (BAD[F]);
              IF SHOWN < SHOW_MAX THEN
                BEGIN
                  INC (SHOWN);
                  WRITE (NAMES[F], ' x=', HX (X));
                  IF F = 5 THEN WRITE (' y=', HX (Y));
                  WRITE (': expected (Rust libm) ', HX (R1));
                  IF F = 2 THEN WRITE (' ', HX (R2));
                  WRITE (', actual (Pascal) ', HX (TO_BITS (A1)));
                  IF F = 2 THEN WRITE (' ', HX (TO_BITS (A2)));
                  WRITELN;
                END;
            END;
        END;
  UNTIL GOT < CHUNK;
  CLOSE (INP);
  ALL_BAD := 0;
  FOR K := 0 TO N_FUNC - 1 DO
    BEGIN
      WRITELN (NAMES[K]:8, TOTAL[K]:10, ' arguments, ', BAD[K], ' not bit-identical');
      ALL_BAD := ALL_BAD + BAD[K];
    END;
  IF ALL_BAD <> 0 THEN
    BEGIN
      WRITELN ('t35_math_check: ', ALL_BAD, ' results differ from Rust libm');
      HALT (1);
    END;
  WRITELN ('t35_math_check: every result bit-identical to Rust libm');
END.
