// Descriptor engine of the ORB feature extractor (Fang et al. 2017, section IV.B): T steered
// BRIEF tests a clock. Each test's two pattern points are rotated by the feature's fixed-point
// sin/cos and rounded to pixels, then the two pixels are read from RB3 (the smoothed window
// around the feature) and compared. Bit-exact with rotate_pattern + describe of
// modules/descriptor/descriptor_kernel.cpp, the golden model:
//   dx = (x cos - y s + 2^(F-1)) >>> F,  dy = (x s + y cos + 2^(F-1)) >>> F,
//   s = sin (steer) or -sin (the paper's equation 4 taken literally),
//   bit = I(A) >= I(B) (paper polarity) or I(A) < I(B) (OpenCV's).
//
// The pattern points come in beside the sin/cos (the pattern ROM, 256 x 4 coordinates, sits
// outside the engine so that a loaded pattern needs no new RTL) and RB3 comes in as a port:
// the window registers belong to LB3/RB3; each of the engine's 2T reads is a window-to-byte
// multiplexer, the RB3 read port that grows with T.
//
// Pipelined, T tests a clock, three register stages (a group's bits come out 3 clocks after it
// goes in), so a feature's 256 tests take ceil(256 / T) + 2 clocks. Each test is a lane
// (descriptor_lane.v: its rotation, two read ports and comparison); the engine holds what the
// lanes share: the sign of sin for descriptor.rotation, the valid bit and the polarity.
`default_nettype none
module descriptor_engine #(
    parameter integer T  = 8,   // tests a clock (descriptor.tests_per_cycle)
    parameter integer F  = 14,  // fraction bits of sin/cos (orientation.frac_bits)
    parameter integer H  = 15,  // RB3 half size: the window is (2H+1) x (2H+1) pixels
    parameter integer CW = 5    // pattern coordinate bits, two's complement (|coordinate| <= 15)
) (
    input  wire                       clk,
    input  wire                       rst,            // synchronous; clears the valid pipeline
    input  wire                       in_valid,       // a group of T tests this clock
    input  wire                       literal,        // descriptor.rotation = paper: turn by -theta
    input  wire                       paper_polarity, // bit = I(A) >= I(B), else I(A) < I(B)
    input  wire signed [F+1:0]        sin_q,
    input  wire signed [F+1:0]        cos_q,
    input  wire [4*CW*T-1:0]          points,         // test t: x1, y1, x2, y2 (x1 lowest) at 4*CW*t
    input  wire [8*(2*H+1)*(2*H+1)-1:0] window,       // RB3: pixel (dx, dy) is byte (dy+H)*(2H+1) + dx+H
    output reg                        out_valid,
    output wire [T-1:0]               bits            // test t of the group in bit t
);
    wire signed [F+1:0] s = literal ? -sin_q : sin_q;
    // The lanes' stages 1-3 carry the data; the valid bit and the polarity travel beside them.
    reg v1, v2, pol1, pol2;
    always @(posedge clk) begin
        v1        <= rst ? 1'b0 : in_valid;
        v2        <= rst ? 1'b0 : v1;
        out_valid <= rst ? 1'b0 : v2;
        pol1      <= paper_polarity;
        pol2      <= pol1;
    end
    genvar t;
    generate
        for (t = 0; t < T; t = t + 1) begin : test
            descriptor_lane #(.F(F), .H(H), .CW(CW)) lane (
                .clk(clk), .paper_polarity(pol2), .s(s), .cos_q(cos_q),
                .points(points[4*CW*t +: 4*CW]), .window(window), .bit_out(bits[t]));
        end
    endgenerate
endmodule
`default_nettype wire
