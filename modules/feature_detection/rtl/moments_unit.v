// Moments unit: m10 and m01 of the radius-15 disc on RB1 (the 31x31 window around a corner), as
// disc_moments() computes them, folded by C: a feature takes C clocks, a slice of the disc's
// lines each, and the unit takes a new feature every C clocks. Two identical axes
// (moments_axis.v): m01 sums RB1's rows, m10 the columns of its transpose.
//
// An axis: the sum over the 31 lines l of the disc of (l - 15) times the sum of the disc's
// pixels on line l (by the disc's symmetry, OpenCV's umax table, the same for rows and columns).
// Folded by C: in clock k of a feature (k = 0..C-1) slot j (j = 0..G-1, G = ceil(31/C)) carries
// line l = jC + k. Each of a slot's 31 positions takes its pixel through a C:1 multiplexer from
// the lines of the slot's band jC..jC+C-1 (0 where the line has no disc pixel there; a position
// no line of the band covers is no input), and a tree over the covered positions, each addition
// a carry-chain adder (carry_adder.v), sums them into the slot's register (stage 1). Stage 2
// weights the slots and accumulates the feature's C slices:
//   sum_j (jC - 15 + k) L_j = sum_j (jC - 15) L_j + k sum_j L_j.
// Everything is computed modulo 2^MW: the whole sum fits MW signed bits, so it comes out exact.
//
// RB1 must hold the feature's window from the clock the unit takes it (in_valid and in_ready)
// through the C - 1 clocks after. LATENCY = C + 1 clocks from in_valid to out_valid: C clocks
// of stage 1 (a slice's line sums into registers), then stage 2 adds the last slice into the
// accumulators that are the outputs. out_valid is high one clock a feature.
`default_nettype none
module moments_unit #(
    parameter integer C  = 1,                       // clocks a feature (moments.cycles_per_feature)
    parameter integer MW = 21,                      // moment ports, two's complement
    parameter integer KW = (C > 1) ? $clog2(C) : 1  // slice index bits (derived)
) (
    input  wire               clk,
    input  wire               rst,        // synchronous; returns to idle
    input  wire               in_valid,
    output wire               in_ready,   // the unit takes the window at this clock's edge
    input  wire [31*31*8-1:0] rb1,        // pixel (u, v), u, v = -15..15: bits (31 (v+15) + u+15) 8 +: 8
    output reg                out_valid,
    output wire [MW-1:0]      m10,
    output wire [MW-1:0]      m01
);
    wire [KW-1:0] k0;  // the slice read this clock
    wire step;         // a slice is read this clock
    generate
        if (C == 1) begin : unfolded
            assign in_ready = 1'b1;
            assign step = in_valid;
            assign k0 = {KW{1'b0}};
        end else begin : folded
            reg [KW-1:0] left;  // slices of the taken feature still to read
            assign in_ready = left == {KW{1'b0}};
            wire take = in_valid && in_ready;
            assign step = take || !in_ready;
            assign k0 = take ? {KW{1'b0}} : C[KW-1:0] - left;
            always @(posedge clk)
                if (rst) left <= {KW{1'b0}};
                else if (take) left <= C[KW-1:0] - 1'b1;
                else if (!in_ready) left <= left - 1'b1;
        end
    endgenerate

    reg step1;
    reg [KW-1:0] k1;
    always @(posedge clk) begin
        step1 <= !rst && step;
        k1 <= k0;
        out_valid <= !rst && step1 && k1 == C[KW-1:0] - 1'b1;
    end

    wire [31*31*8-1:0] rb1_t;  // RB1 transposed: columns as lines
    genvar u, v;
    generate
        for (v = 0; v < 31; v = v + 1) begin : row
            for (u = 0; u < 31; u = u + 1) begin : col
                assign rb1_t[8*(31*u+v)+:8] = rb1[8*(31*v+u)+:8];
            end
        end
    endgenerate

    // The axes (moments_axis.v): RB1's rows give m01, its columns m10.
    moments_axis #(.C(C), .MW(MW)) rows (.clk(clk), .win(rb1), .k0(k0), .k1(k1), .step1(step1), .moment(m01));
    moments_axis #(.C(C), .MW(MW)) cols (.clk(clk), .win(rb1_t), .k0(k0), .k1(k1), .step1(step1), .moment(m10));
endmodule
`default_nettype wire
