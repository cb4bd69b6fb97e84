(*============================================================================*)
(* t35_arctan_check: prints ARC_TAN of unit T35 for a fixed list of edge      *)
(* inputs, one line per case: "Z N RESULT", each a Double in scientific       *)
(* notation with 17 significant digits (FPC's Str(X:24), leading blank        *)
(* dropped), e.g. "-1.0000000000000000E-006". 17 digits give back the exact   *)
(* Double, so a comparing program should parse Z and N from this file and     *)
(* call its own ARC_TAN on them.                                              *)
(*                                                                            *)
(* No case makes Z/N overflow: FPC traps floating-point overflow, invalid     *)
(* operation and division by zero (runtime errors 205, 207, 200), so such a   *)
(* case would end the program instead of printing a line.                     *)
(*============================================================================*)
PROGRAM T35_ARCTAN_CHECK;

USES T35;

CONST HUGE = 1.7976931348623157E308;     (* largest finite Double *)

FUNCTION F (X :REAL) :SHORTSTRING;
VAR S :SHORTSTRING;
BEGIN
  STR (X:24, S);
  WHILE (LENGTH(S) > 0) AND (S[1] = ' ') DO DELETE (S, 1, 1);
  F := S;
END;

(* The Double next to X, away from zero (UP) or towards zero (DOWN); X > 0.   *)
(* A variant record, not ABSOLUTE: FPC 3.2.2 -O2 keeps an ABSOLUTE-aliased   *)
(* local Double in a register and loses the integer write (seen here).       *)
TYPE TBITS = RECORD CASE BYTE OF
  0 : (D :REAL);
  1 : (B :INT64);
END;

FUNCTION NEXT_UP (X :REAL) :REAL;
VAR U :TBITS;
BEGIN
  U.D := X; U.B := U.B + 1; NEXT_UP := U.D;
END;

FUNCTION NEXT_DOWN (X :REAL) :REAL;
VAR U :TBITS;
BEGIN
  U.D := X; U.B := U.B - 1; NEXT_DOWN := U.D;
END;

PROCEDURE C (Z, N :REAL);
BEGIN
  WRITELN (F(Z), ' ', F(N), ' ', F(ARC_TAN(Z, N)));
END;

VAR E, EU, ED, EP, EM, NZ :REAL;
    K :INTEGER;
    ZS :ARRAY [1..3] OF REAL;

BEGIN
  E  := 0.000001;                 (* EPS_ARC as a Double                      *)
  EU := NEXT_UP (E);              (* the smallest Double above EPS_ARC        *)
  ED := NEXT_DOWN (E);            (* the largest Double below EPS_ARC         *)
  EP := 1.0000001E-6;
  EM := 0.9999999E-6;
  NZ := -0.0;                     (* negative zero                            *)
  ZS[1] := 1.0; ZS[2] := -1.0; ZS[3] := 0.0;

  (*--- N around +-EPS_ARC, Z = 1, -1, 0 ---*)
  FOR K := 1 TO 3 DO
  BEGIN
    C (ZS[K],  E);  C (ZS[K], -E);
    C (ZS[K],  EU); C (ZS[K], -EU);
    C (ZS[K],  ED); C (ZS[K], -ED);
    C (ZS[K],  EP); C (ZS[K], -EP);
    C (ZS[K],  EM); C (ZS[K], -EM);
  END;

  (*--- Z around +-EPS_ARC, N = 0, -0, EPS_ARC, -EPS_ARC ---*)
  C ( E, 0.0);  C (-E, 0.0);  C ( E, NZ);  C (-E, NZ);
  C ( EU, 0.0); C (-EU, 0.0); C ( EU, NZ); C (-EU, NZ);
  C ( ED, 0.0); C (-ED, 0.0);
  C ( EP, 0.0); C (-EP, 0.0); C ( EP, NZ); C (-EP, NZ);
  C ( EM, 0.0); C (-EM, 0.0);
  C ( E, E);   C (-E, -E);   C ( E, -E);  C (-E, E);
  C ( EU, E);  C ( EU, -E);  C (-EU, E);  C (-EU, -E);
  C ( EP, EP); C ( EP, -EP); C (-EP, EP); C (-EP, -EP);
  C ( EM, EM); C ( EM, -EM);

  (*--- zeros, negative zero ---*)
  C (0.0, 0.0); C (0.0, NZ); C (NZ, 0.0); C (NZ, NZ);
  C (0.0, 1.0); C (NZ, 1.0); C (0.0, -1.0); C (NZ, -1.0);
  C (1.0, 0.0); C (-1.0, 0.0); C (1.0, NZ); C (-1.0, NZ);

  (*--- the four quadrants, the truncated PI_ ---*)
  C (1.0, 1.0); C (1.0, -1.0); C (-1.0, -1.0); C (-1.0, 1.0);
  C (3.0, 4.0); C (-3.0, -4.0); C (4.0, -3.0); C (-4.0, 3.0);
  C (1.0E-7, -1.0); C (-1.0E-7, -1.0); C (4.9E-324, -1.0); C (-4.9E-324, -1.0);
  C (0.5, 0.8660254037844386); C (0.5, -0.8660254037844386);

  (*--- big and tiny values (no overflow of Z/N) ---*)
  C (1.0E300, 1.0);  C (1.0, 1.0E300);  C (-1.0E300, -1.0); C (1.0E300, -1.0);
  C (1.0E300, 1.0E300); C (-1.0E300, 1.0E300); C (1.0E300, -1.0E300);
  C (1.0E-300, 1.0E300); C (-1.0E-300, -1.0E300);
  C (1.0E300, 1.0E-5); C (-1.0E300, -1.0E-5);
  C (1.0E10, -2.0E-6); C (-1.0E10, 2.0E-6);
  C (HUGE, 1.0); C (-HUGE, -1.0); C (HUGE, -HUGE); C (1.0, HUGE); C (-1.0, -HUGE);
  C (HUGE, 0.0); C (-HUGE, NZ); C (HUGE, E);
END.
