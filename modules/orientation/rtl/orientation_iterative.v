// Orientation unit, iterative (orientation.rtl_style iterative: R = 1; folded: R = 4): the same
// arithmetic as orientation_unit.v and orientation() (word-length truncation, the two squares,
// r = floor(sqrt((a^2 + b^2) << 2F)), q = (|num| << 2F + floor(r/2)) / r, clamp and sign), on
// one restoring square-root step and one restoring divider step that each retire R bits a clock,
// the divider shared by sin and cos, and one set of registers reused from step to step. One
// feature at a time; in_ready says when it takes the next.
//
// LATENCY = 6 + ceil(K/R) + 2 ceil(Q/R) clocks from in_valid to out_valid (K = N+F+1 root bits,
// Q = F+1 quotient bits): take the moments (magnitudes, bit length), keep N bits, the two
// multipliers and their sum into the radicand, ceil(K/R) square-root clocks, load sin's dividend,
// ceil(Q/R) divider clocks, load cos's, ceil(Q/R) more, the output. The unit takes the next
// feature in its output clock: a new feature every LATENCY - 1 clocks.
// Padding K and Q to whole clocks costs nothing: leading zero radicand pairs give leading zero
// root bits, and a dividend shifted in from further up gives leading zero quotient bits.
`default_nettype none
module orientation_iterative #(
    parameter integer N  = 8,   // word length kept of the moments (paper: 8)
    parameter integer F  = 14,  // fraction bits of sin/cos
    parameter integer MW = 21,  // moment width, two's complement (paper: 21 bits for +-624750)
    parameter integer R  = 1    // square-root and quotient bits a clock
) (
    input  wire                 clk,
    input  wire                 rst,        // synchronous; returns to idle
    input  wire                 in_valid,
    output wire                 in_ready,   // the unit takes the moments at this clock's edge
    input  wire signed [MW-1:0] m10,
    input  wire signed [MW-1:0] m01,
    output reg                  out_valid,  // one clock a feature
    output reg  signed [F+1:0]  sin_q,      // -2^F .. 2^F
    output reg  signed [F+1:0]  cos_q
);
    localparam integer K = N + F + 1;  // root bits: sqrt((2^(2N+1)) << 2F) < 2^K
    localparam integer Q = F + 1;      // quotient bits: q <= 2^F + 1 < 2^Q
    localparam integer KS = (K + R - 1) / R, QS = (Q + R - 1) / R;  // clocks of each
    localparam integer KP = KS * R, QP = QS * R;                    // bits they retire
    localparam integer RW = 2 * (KP - F);  // radicand bits above its 2F low zeros (>= the sum's 2N+1)
    localparam integer DW = N + 2 * F + 1;  // dividend |num| << 2F + floor(r/2)
    localparam integer LW = $clog2(MW + 1);
    localparam integer CW = $clog2(KS + 1);
    localparam integer SQRT_LAST = KS - 1, DIVIDE_LAST = QS - 1;
    localparam [2:0] IDLE = 0, KEEP = 1, SQUARE = 2, SQRT = 3, LOAD = 4, DIVIDE = 5, OUTPUT = 6;

    reg [2:0] state;
    reg [CW-1:0] count;  // clocks left in SQRT or DIVIDE
    reg second;          // DIVIDE: cos (sin done)
    reg [MW-1:0] a, b;   // |m10|, |m01|, then their N kept bits
    reg [LW-1:0] used;
    reg s10, s01, zero;
    reg [RW-1:0] rad;    // radicand bits still to come, top first
    reg [KP:0] rem;      // square root: <= 2 root; divider: < r
    reg [KP-1:0] root;   // r once the square root is done: the divisor
    reg [QP-1:0] dvd;    // dividend bits still to come, the quotient shifted in behind them
    reg [Q-1:0] quo_s;   // sin's quotient while cos divides

    assign in_ready = state == IDLE || state == OUTPUT;
    wire take = in_valid && in_ready;

    wire [MW-1:0] abs10, abs01;
    wire [LW-1:0] used0;
    moment_magnitudes #(.MW(MW)) magnitudes (.m10(m10), .m01(m01), .abs10(abs10), .abs01(abs01), .used(used0));
    wire [N-1:0] ta, tb;
    moment_keep #(.N(N), .MW(MW)) keep (.a(a), .b(b), .used(used), .ta(ta), .tb(tb));

    // R square-root steps: cur = 4 rem + next two bits, trial = 4 root + 1; a bit 1 if it fits.
    reg [KP:0] s_rem;
    reg [KP-1:0] s_root;
    reg [RW-1:0] s_rad;
    reg [KP+2:0] s_cur;
    reg [KP+3:0] s_diff;
    // R divider steps: cur = 2 rem + next dividend bit; a quotient bit 1 if r fits.
    reg [K-1:0] d_rem;
    reg [QP-1:0] d_dvd;
    reg [K:0] d_cur;
    reg [K+1:0] d_diff;
    integer i;
    always @* begin
        s_rem = rem;
        s_root = root;
        s_rad = rad;
        d_rem = rem[K-1:0];
        d_dvd = dvd;
        for (i = 0; i < R; i = i + 1) begin
            s_cur = {s_rem, s_rad[RW-1:RW-2]};
            s_diff = {1'b0, s_cur} - {2'b00, s_root, 2'b01};
            s_rem = s_diff[KP+3] ? s_cur[KP:0] : s_diff[KP:0];
            s_root = {s_root[KP-2:0], ~s_diff[KP+3]};
            s_rad = s_rad << 2;
            d_cur = {d_rem, d_dvd[QP-1]};
            d_diff = {1'b0, d_cur} - {2'b00, root[K-1:0]};
            d_rem = d_diff[K+1] ? d_cur[K-1:0] : d_diff[K-1:0];
            d_dvd = {d_dvd[QP-2:0], ~d_diff[K+1]};
        end
    end

    // The two multipliers and their sum, the radicand's top bits.
    wire [2*N-1:0] sqa = a[N-1:0] * a[N-1:0], sqb = b[N-1:0] * b[N-1:0];
    wire [2*N:0] sum = {1'b0, sqa} + {1'b0, sqb};

    // The dividend of sin (|m01| kept) or cos (|m10| kept) from r: hi = D >> QP < r since q < 2^Q.
    wire [N-1:0] num = second ? a[N-1:0] : b[N-1:0];
    wire [DW-1:0] dividend = {1'b0, num, {(2 * F){1'b0}}} + {{(DW - K + 1){1'b0}}, root[K-1:1]};

    wire signed [F+1:0] sin_v, cos_v;
    sincos_output #(.F(F)) result (.quo_s(quo_s), .quo_c(dvd[Q-1:0]), .s10(s10), .s01(s01), .zero(zero),
                                   .sin_v(sin_v), .cos_v(cos_v));

    always @(posedge clk) begin
        out_valid <= 1'b0;
        if (rst) begin
            state <= IDLE;
        end else begin
            case (state)
                KEEP: begin
                    a <= {{(MW - N) {1'b0}}, ta};
                    b <= {{(MW - N) {1'b0}}, tb};
                    zero <= used == 0;  // both moments zero: angle 0
                    state <= SQUARE;
                end
                SQUARE: begin
                    rad <= {{(RW - 2 * N - 1) {1'b0}}, sum};
                    rem <= 0;
                    root <= 0;
                    count <= SQRT_LAST[CW-1:0];
                    state <= SQRT;
                end
                SQRT: begin
                    rem <= s_rem;
                    root <= s_root;
                    rad <= s_rad;
                    count <= count - 1'b1;
                    second <= 1'b0;
                    if (count == 0) state <= LOAD;
                end
                LOAD: begin
                    if (second) quo_s <= dvd[Q-1:0];
                    rem <= {{(KP + 1 - (DW - QP)) {1'b0}}, dividend[DW-1:QP]};
                    dvd <= dividend[QP-1:0];
                    count <= DIVIDE_LAST[CW-1:0];
                    state <= DIVIDE;
                end
                DIVIDE: begin
                    rem <= {{(KP + 1 - K) {1'b0}}, d_rem};
                    dvd <= d_dvd;
                    count <= count - 1'b1;
                    if (count == 0) begin
                        second <= 1'b1;
                        state <= second ? OUTPUT : LOAD;
                    end
                end
                default: begin  // IDLE, OUTPUT
                    if (state == OUTPUT) begin
                        sin_q <= sin_v;
                        cos_q <= cos_v;
                        out_valid <= 1'b1;
                    end
                    state <= take ? KEEP : IDLE;
                end
            endcase
            if (take) begin
                a <= abs10;
                b <= abs01;
                used <= used0;
                s10 <= m10[MW-1];
                s01 <= m01[MW-1];
            end
        end
    end
endmodule
`default_nettype wire
